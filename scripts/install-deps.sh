#!/usr/bin/env bash
# Installs the Debian 12 packages Overtop builds and tests with; skips what is present.
set -euo pipefail
# A fresh Debian 12 lacks two that no listed package depends on (apt skips Recommends here):
# libxrandr-dev for GLFW's X11 header, python3-numpy for VTK's numpy_support in the VTK checks.
# clang-14 builds the libFuzzer targets (fuzz/, scripts/fuzz.sh); their runtime (libFuzzer, ASan,
# UBSan for clang) is libclang-rt-14-dev, which clang-14 only recommends.
packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libhwy-dev libgtest-dev libgmock-dev libbenchmark-dev
  nlohmann-json3-dev libcli11-dev libfmt-dev
  libosmesa6-dev mesa-common-dev libimgui-dev libstb-dev libglfw3-dev libx11-dev libxrandr-dev
  libavcodec-dev libavformat-dev libswscale-dev libavutil-dev
  libopenmpi-dev openmpi-bin
  ffmpeg python3-vtk9 python3-numpy xvfb
  clang-14 libclang-rt-14-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
