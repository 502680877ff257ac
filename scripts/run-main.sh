#!/usr/bin/env bash
# The main job: set up and build, then print the chosen Vulkan device and run the compute self-check,
# which writes out/selfcheck.exr and out/selfcheck.png.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build/bin/ghost-info --validation --self-check out/selfcheck
