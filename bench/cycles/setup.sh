#!/usr/bin/env bash
# Set-up of the Cycles comparison benchmark (bench/cycles): installs Debian 12's Blender (3.4.1, with Cycles) and
# the numpy its Python uses, through scripts/install-deps.sh. Not run by CI or by the main job; run it once, as
# root (or with sudo), on the machine that runs `cmake --build build --target ghost-bench-cycles`.
set -euo pipefail

cd "$(dirname "$0")/../.."
bash scripts/install-deps.sh blender python3-numpy
blender --version | head -n 1
