#!/usr/bin/env bash
# The hardening checks (issue #8): the whole test suite, GL tests included,
# built with clang under ASan + UBSan in build-sanitize, plus a 30-second libFuzzer smoke run
# of each fuzz target (ctest label "fuzz", tests/fuzz/README.md). Every library is also
# instrumented for libFuzzer's coverage feedback, so one build serves both. A crash, leak,
# timeout or sanitizer report fails. Build type Sanitize: -O2 with line tables (CMakeLists.txt).
set -euo pipefail
cd "$(dirname "$0")/.."
# Third-party leaks only; the suppressed-leak summary is not printed, since the hostile tests
# compare `bumpview check` output (which now uses OSMesa) with what they expect.
export LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp:print_suppressions=0"
# ASan's frames are bigger: 1000 nested nodes (the default nesting limit) need 10-12 MiB of
# stack in this build against under 1 MiB in the release build (spec/limits.md, "Stack use").
ulimit -s 32768
# ASan's default fast unwinding: the slow unwinder (fast_unwind_on_malloc=0) hangs the GL tests
# inside llvmpipe (FloatTarget.HasNoNanOrInfPixel sat at 2 CPU-seconds for 10 minutes). The
# tests that read corrupt PNGs need it for the OpenImageIO suppression and get it as ctest tests
# of their own (SLOW_UNWIND in tests/CMakeLists.txt).
BUMPVIEW_BUILD_DIR=build-sanitize \
  BUMPVIEW_CMAKE_ARGS="-DCMAKE_BUILD_TYPE=Sanitize -DCMAKE_C_COMPILER=/usr/bin/clang -DCMAKE_CXX_COMPILER=/usr/bin/clang++ \
    -DBUMPVIEW_WERROR=ON -DBUMPVIEW_SANITIZE=address,undefined -DBUMPVIEW_BUILD_FUZZERS=ON \
    -DBUMPVIEW_BUILD_BENCHMARKS=OFF ${BUMPVIEW_CMAKE_ARGS:-}" \
  scripts/test.sh "$@"
