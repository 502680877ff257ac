#!/usr/bin/env bash
# Set-up of the Cycles comparison benchmark (bench/cycles): installs Debian 12's Blender (3.4.1, with Cycles) and
# the numpy its Python uses. Not run by CI or by scripts/install-deps.sh; run it once, as root (or with sudo), on
# the machine that runs `cmake --build build --target ghost-bench-cycles`.
set -euo pipefail

PACKAGES=(blender python3-numpy)
missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "bench/cycles/setup.sh: ${PACKAGES[*]} already installed ($(blender --version 2>/dev/null | head -n 1))"
  exit 0
fi
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "bench/cycles/setup.sh: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq "${missing[@]}"
blender --version | head -n 1
