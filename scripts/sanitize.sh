#!/usr/bin/env bash
# The hardening checks (issue #8): the non-GL test suite under ASan + UBSan in build-sanitize,
# then a 30-second libFuzzer smoke run of each fuzz target (clang, ASan + UBSan) in build-fuzz.
# A crash, leak, timeout or sanitizer report fails. Not part of .ci/run yet: together with the
# main suite it does not fit CI's 25-minute budget on 2 cores (the sanitizer build and its 267
# tests take about 12-14 minutes here; tests/fuzz/README.md has the fuzz runs). The GL tests
# (llvmpipe) are not built here.
set -euo pipefail
cd "$(dirname "$0")/.."
export LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp"  # third-party leaks only
# Full malloc stacks: with gcc's fast unwinding, OpenImageIO's leak stops in libstdc++ and the
# libOpenImageIO suppression does not match (ImageIoTest.TruncatedPixelData failed without it).
export ASAN_OPTIONS="fast_unwind_on_malloc=0"
BUMPVIEW_BUILD_DIR=build-sanitize \
  BUMPVIEW_CMAKE_ARGS="-DBUMPVIEW_WERROR=ON -DBUMPVIEW_SANITIZE=address,undefined -DBUMPVIEW_BUILD_GL_TESTS=OFF -DBUMPVIEW_BUILD_BENCHMARKS=OFF" \
  scripts/test.sh
tests/fuzz/smoke.sh build-fuzz
