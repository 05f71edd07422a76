#!/usr/bin/env bash
# Installs every Debian package that building, testing and benchmarking bumpview
# needs. Idempotent: packages already present are skipped, and apt is not
# touched at all when nothing is missing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config
  libglm-dev libopenimageio-dev libglfw3-dev libosmesa6-dev python3-glad
  libpugixml-dev zlib1g-dev libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev
  nlohmann-json3-dev python3-matplotlib xvfb xauth openimageio-tools fonts-dejavu-core chromium
  clang libclang-rt-14-dev libfreetype-dev
)
# Optional extras, never needed by the build or CI. The comparison benchmarks
# (bench/README.md) use BUMPVIEW_SETUP_EXTRA="libcoin-dev view3dscene xvfb xauth".
if [[ "${BUMPVIEW_SETUP_EXTRA:-}" != "" ]]; then
  read -r -a extra <<<"$BUMPVIEW_SETUP_EXTRA"
  packages+=("${extra[@]}")
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
sudo_cmd=()
[[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
