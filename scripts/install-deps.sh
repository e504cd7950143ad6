#!/usr/bin/env bash
# Installs the Debian packages Seamline builds and tests with (clang and its
# runtime libraries: the fuzz targets, which CI runs; docs/testing.md).
# Quiet and quick when everything is already present; uses sudo when not root.
# libfreenect-dev brings libfreenect0.5, whose fakenect player the Kinect v1 test uses.
set -euo pipefail

# Exactly what the build, the tests and CI use (issue 14), with who uses it.
# `install-deps.sh --app` installs only what the programs need (the README's first
# command: no PCL, CGAL, GoogleTest or clang); without it, everything (the test
# command, CI).
app_packages=(
  # the toolchain; build-essential brings dpkg-dev, whose dpkg-shlibdeps gives the
  # .deb its Depends (cpack, the package.deb test); ccache is optional but CI uses it
  build-essential cmake ninja-build ccache pkg-config
  # the programs: Qt + VTK (workbench; libqt5svg5 draws its SVG icons), OpenCV
  # (capture images), Eigen, OpenNI2 and libfreenect (capture), yaml-cpp, JSON, CLI11,
  # nanoflann (the torch clearance check's k-d tree); Mesa draws the view where there
  # is no GPU driver, Xvfb runs the workbench without a display (the README's
  # --screenshot variant); libpng and libjpeg read and write the images
  # (core/image_file.h)
  libvtk9-qt-dev qtbase5-dev libqt5opengl5-dev libqt5svg5
  libpng-dev libjpeg-dev libopencv-dev libeigen3-dev libopenni2-dev libfreenect-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libnanoflann-dev libgl1-mesa-dri xvfb xauth
)
test_packages=(
  # the tests: GoogleTest, PCL (the reference loop and PCD cross-checks), CGAL (its
  # Efficient RANSAC in bench_cgal), GNU time for scripts/bench-10m.sh's peak memory
  libgtest-dev libpcl-dev libcgal-dev time
  # CI's fuzz and sanitizer phases (clang, libFuzzer, OpenMP for clang); the style
  # test (style.clang_format, .clang-format)
  clang libclang-rt-14-dev libomp-14-dev clang-format
)
case "${1:-}" in
  "") packages=("${app_packages[@]}" "${test_packages[@]}") ;;
  --app) packages=("${app_packages[@]}") ;;
  *) echo "usage: install-deps.sh [--app]  (--app: only what the programs need, not the tests)" >&2; exit 2 ;;
esac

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
