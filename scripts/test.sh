#!/usr/bin/env bash
# Installs what is missing, builds bumpview and runs the whole test suite
# through ctest, one ctest test per test executable (tests/CMakeLists.txt). Extra
# arguments go to ctest (e.g. -L gl, -R parser).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build=${BUMPVIEW_BUILD_DIR:-build}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo ${BUMPVIEW_CMAKE_ARGS:-} >/dev/null
cmake --build "$build" -j"$(nproc)"
cd "$build"
ctest --output-on-failure -j"$(nproc)" --timeout 600 "$@"
