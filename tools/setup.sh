#!/usr/bin/env bash
# installs the debian packages talus needs, only those that are missing.
set -euo pipefail
packages=(
  g++ cmake make pkg-config
  libeigen3-dev libtomlplusplus-dev libcli11-dev libfmt-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev libomp-dev libboost-dev libopenmpi-dev openmpi-bin
  clang libclang-rt-dev
  python3-matplotlib python3-numpy python3-vtk9
  pybind11-dev python3-dev python3-pytest
  python3-nbclient python3-nbformat python3-ipykernel
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "talus setup: installing ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
