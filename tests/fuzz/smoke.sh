#!/usr/bin/env bash
# CI: builds the fuzz targets with clang (ASan + UBSan) in BUILD (default build-fuzz) and
# runs each for BUMPVIEW_FUZZ_SMOKE_SECONDS (30) seconds through ctest -L fuzz. Any crash, leak,
# timeout or sanitizer report fails its ctest and so this script (and CI).
set -euo pipefail
cd "$(dirname "$0")/../.."
bash scripts/setup.sh  # clang and libclang-rt-14-dev (libFuzzer) come from its package list
build=${1:-build-fuzz}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=/usr/bin/clang -DCMAKE_CXX_COMPILER=/usr/bin/clang++ \
  -DBUMPVIEW_BUILD_FUZZERS=ON -DBUMPVIEW_SANITIZE=address,undefined -DBUMPVIEW_BUILD_GL_TESTS=OFF \
  -DBUMPVIEW_BUILD_BENCHMARKS=OFF -DBUMPVIEW_FUZZ_SMOKE_SECONDS="${BUMPVIEW_FUZZ_SMOKE_SECONDS:-30}" >/dev/null
cmake --build "$build" -j"$(nproc)" --target classic_fuzzer xml_fuzzer gzip_fuzzer image_fuzzer normalmap_fuzzer \
  load_mesh_fuzzer
cd "$build"
ctest --output-on-failure -j"$(nproc)" -L fuzz
