#!/usr/bin/env bash
# Installs the Debian 12 packages Raystage needs to build, test and run (idempotent).
# Debian's paraview-dev does not pull in everything find_package(ParaView) needs; this list does.
set -euo pipefail

PACKAGES=(
  paraview paraview-dev python3-paraview libglm-dev libopenexr-dev
  xvfb xauth x11-utils mesa-utils libgl1-mesa-dri
  qtbase5-dev qttools5-dev libqt5svg5-dev qtxmlpatterns5-dev-tools libqt5opengl5-dev
  libutfcpp-dev libx11-dev libxt-dev libgl-dev libglew-dev libgl2ps-dev zlib1g-dev libtiff-dev
  libtheora-dev python3-dev python3-mpi4py libnetcdf-dev mpi-default-dev mpi-default-bin libxml2-dev liblzma-dev
  liblz4-dev libjpeg-dev libhdf5-dev libgdal-dev libfreetype-dev libavformat-dev libavcodec-dev
  libavutil-dev libswscale-dev libeigen3-dev libexpat1-dev libboost-dev libpng-dev
  libprotobuf-dev protobuf-compiler libcgns-dev libfmt-dev libdouble-conversion-dev
  cmake g++ make ninja-build python3-numpy
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "raystage: installing ${#missing[@]} missing packages: ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
