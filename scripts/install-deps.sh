#!/usr/bin/env bash
# Installs the Debian packages Seamline builds and tests with (clang and its
# runtime libraries: the fuzz targets, which CI runs; docs/testing.md).
# Quiet and quick when everything is already present; uses sudo when not root.
# libfreenect-dev brings libfreenect0.5, whose fakenect player the Kinect v1 test uses.
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config
  libpcl-dev libvtk9-qt-dev qtbase5-dev libqt5opengl5-dev libqt5svg5
  libopencv-dev libeigen3-dev libopenni2-dev libyaml-cpp-dev nlohmann-json3-dev
  libgtest-dev libbenchmark-dev libcli11-dev libfreenect-dev
  xvfb xauth libgl1-mesa-dri time
  clang libclang-rt-14-dev libomp-14-dev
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

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then SUDO="sudo"; else
    echo "install-deps: need root or sudo to install: ${missing[*]}" >&2; exit 1
  fi
fi

echo "install-deps: installing ${#missing[@]} package(s): ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
