#!/usr/bin/env bash
# Installs what render3d needs on Debian 12 (as root, or with sudo when available).
set -euo pipefail
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
# openscad-mcad: OpenSCAD's example023 uses MCAD, only a Recommends of openscad.
# nettle-dev: SHA-256 of the batch command (apps/render3d/batch/sha256.cpp).
PACKAGES=(
  build-essential cmake ninja-build ccache pkg-config python3 python3-venv python3-dev
  libglm-dev libcgal-dev libgmp-dev libmpfr-dev libboost-dev libeigen3-dev
  libopenmesh-dev libpng-dev libopenimageio-dev openimageio-tools libopencv-core-dev python3-imath
  catch2 libfmt-dev libcli11-dev nlohmann-json3-dev pybind11-dev
  libembree-dev nettle-dev
  libpolyclipping-dev libdxflib-dev libfreetype-dev libharfbuzz-dev libfontconfig-dev fonts-liberation2 zlib1g-dev
  clang-14 libclang-rt-14-dev
  povray openscad openscad-mcad
  libegl-dev libgl-dev libgl1-mesa-dri
  libcpp-httplib-dev chromium nodejs
  debootstrap
)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
