#!/usr/bin/env bash
# Installs every Debian 12 package this project needs to build, test and run; with arguments, those packages
# instead (the optional set-ups use it, e.g. bench/cycles/setup.sh).
# Idempotent: packages already installed are skipped, and nothing runs when all are present.
# Run as root (or with sudo available) on a fresh Debian 12 machine.
#   usage: scripts/install-deps.sh [PACKAGE ...]
set -euo pipefail

PACKAGES=(
  # toolchain
  build-essential cmake pkg-config git
  # Vulkan loader, Mesa's CPU driver (lavapipe), validation layers, vulkaninfo
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers vulkan-tools
  # runtime GLSL -> SPIR-V and the SPIR-V optimizer
  glslang-dev glslang-tools spirv-tools
  # volumes
  libopenvdb-dev libnanovdb-dev libboost-dev libboost-iostreams-dev libtbb-dev libblosc-dev zlib1g-dev
  # surfaces, images, JSON
  libtinygltf-dev libmeshoptimizer-dev nlohmann-json3-dev libopenexr-dev libimath-dev libstb-dev libpng-dev
  # editor
  libglfw3-dev libimgui-dev
  # tests (GoogleTest, a virtual display for the editor tests)
  googletest libgtest-dev xvfb xauth
  # ghost-compare's report: plots (matplotlib, run by the system python3), and the headless browser its test uses
  python3-matplotlib chromium
  # the Python module `ghost` (python/): pybind11 and Python's headers, numpy arrays, its pytest tests (the
  # examples in scripts/examples/ plot with python3-matplotlib, above, and run without it too)
  pybind11-dev python3-dev python3-numpy python3-pytest
)
if [ $# -gt 0 ]; then PACKAGES=("$@"); fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages already installed"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done"
