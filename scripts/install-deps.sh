#!/usr/bin/env bash
# Installs everything cobeam needs to build, test and plot, from Debian 12 packages only.
set -euo pipefail
packages=(
  build-essential cmake
  libeigen3-dev libtomlplusplus-dev libcli11-dev libfmt-dev nlohmann-json3-dev libomp-dev zlib1g-dev
  libgtest-dev libbenchmark-dev valgrind
  python3 python3-numpy python3-matplotlib python3-meshio
  python3-dev pybind11-dev python3-pytest python3-pandas
  calculix-ccx gmsh
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
