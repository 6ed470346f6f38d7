#!/bin/sh
# Installs what hempdem needs on Debian 12 (apt-get), then configures and
# builds it in ./build. Safe to run again: it skips what is already done.
set -eu
cd "$(dirname "$0")"
packages="gcc meson ninja-build pkg-config libglib2.0-dev libyaml-dev libhdf5-dev libcairo2-dev python3 python3-h5py python3-numpy python3-vtk9 libopenmpi-dev openmpi-bin valgrind"
missing=""
for p in $packages; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends $missing
fi
[ -f build/build.ninja ] || meson setup build --buildtype=release
meson compile -C build
