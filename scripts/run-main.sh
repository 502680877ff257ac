#!/usr/bin/env bash
# The main job: set up and build, print the chosen Vulkan device and run the compute self-check, then render the
# default scene with the Null-Scattering graph (path tracing with delta and ratio tracking, accumulated and tone
# mapped): out/default/ToneMapper.output.png (display), out/default/*.exr (linear), out/default/profile.json.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build/bin/ghost-info --validation --self-check out/selfcheck
build/bin/ghost-render --scene scenes/default.json --graph graphs/null_scattering.json \
    --frames "${GHOST_MAIN_FRAMES:-32}" --res "${GHOST_MAIN_RES:-320x180}" \
    --out out/default --profile out/default/profile.json
