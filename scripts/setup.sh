#!/usr/bin/env bash
# Installs the Debian 12 packages inundate needs (only those that are missing) and builds it.
# Usage: scripts/setup.sh            install + configure + build everything (Release, Ninja) into build/release
#        scripts/setup.sh TARGET...  the same, building only the named targets (quickstart: inundate)
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libsuitesparse-dev libhdf5-dev libyaml-cpp-dev libcli11-dev libspdlog-dev libfmt-dev
  nlohmann-json3-dev libgtest-dev libbenchmark-dev libomp-dev hdf5-tools
  libgdal-dev gdal-bin libcgal-dev libgmp-dev libmpfr-dev
  libopenvdb-dev libboost-iostreams-dev libtbb-dev libblosc-dev
)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "[setup] installing missing packages: ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

source scripts/usable_cpus.sh
jobs=$(usable_cpus)
# A CGAL or OpenVDB translation unit takes up to about 1.5 GB to compile: no more jobs than memory allows.
mem_kb=$(awk '/^MemAvailable:/ {print $2}' /proc/meminfo 2>/dev/null || echo 0)
if [ "${mem_kb:-0}" -gt 0 ] && [ $(( mem_kb / 1500000 )) -lt "$jobs" ]; then jobs=$(( mem_kb / 1500000 )); fi
[ "$jobs" -ge 1 ] || jobs=1
cmake --preset release >/dev/null
if [ $# -gt 0 ]; then
  cmake --build --preset release -j "$jobs" --target "$@"
else
  cmake --build --preset release -j "$jobs"
fi
