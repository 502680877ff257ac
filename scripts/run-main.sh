#!/usr/bin/env bash
# The main job: set up and build, print the chosen Vulkan device and run the compute self-check, then compare the
# methods whose graphs exist (ghost_restir, baseline, null_scattering) on the default scene at equal time with
# ghost-compare, against a converged reference (rendered once, then cached under build/reference-cache). Ends
# with the summary table and the path of out/compare/report.html.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build/bin/ghost-info --validation --self-check out/selfcheck
graphs=""
for g in ghost_restir baseline null_scattering; do
  if [ -f "graphs/$g.json" ]; then graphs="${graphs:+$graphs,}$g"; fi
done
echo "main: comparing $graphs on scenes/default.json (equal time)"
build/bin/ghost-compare --scene scenes/default.json --graphs "$graphs" --equal-time \
    --res "${GHOST_MAIN_RES:-128x72}" --frames "${GHOST_MAIN_FRAMES:-8}" \
    --reference-spp "${GHOST_MAIN_REFERENCE_SPP:-256}" --out out/compare
