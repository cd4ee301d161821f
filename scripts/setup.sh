#!/usr/bin/env bash
# Installs the Debian 12 packages fragsph needs and builds it (CMake, Release) into ./build.
# Run as root on a fresh machine. Extra CMake options can be passed through: ./scripts/setup.sh -DFRAGSPH_NATIVE=ON
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake g++ pkg-config
  libeigen3-dev libtomlplusplus-dev libcli11-dev libfmt-dev nlohmann-json3-dev
  libopenmpi-dev openmpi-bin libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-numpy python3-matplotlib python3-meshio
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build build -j "$(nproc)"
