#!/usr/bin/env bash
# Installs the Debian 12 packages oversea builds and runs with (see
# ../shared/TOOLCHAIN.md). Idempotent: when every package is already present it
# only asks dpkg and returns in well under a second.
set -euo pipefail

packages=(
  cmake g++ ninja-build pkg-config git
  libeigen3-dev libcgal-dev libfcl-dev
  libopenmpi-dev openmpi-bin
  petsc-dev
  libvtk9-dev
  libgtest-dev libyaml-cpp-dev
  python3 python3-matplotlib python3-vtk9 python3-numpy
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
