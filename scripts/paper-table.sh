#!/usr/bin/env bash
# The paper's comparison table on this device (not run by CI; about 30-60 minutes on a 2-core lavapipe machine
# with the defaults): ghost-compare of Ghost ReSTIR, the Baseline and Null-Scattering at equal time on the
# paper's kinds of scene, then a Markdown table (scripts/paper_table.py) beside what the paper reports.
#   usage: [RES=96x54] [FRAMES=8] [REFERENCE_SPP=256] [MODE=--equal-time|--equal-frames] [OUT=build/paper-table]
#          scripts/paper-table.sh [scene ...]
# Default scenes: cloud (the Disney cloud), explosion (multiple scattering), street_smoke (single scattering,
# surfaces, coloured lights), plume (g = -0.95 under the sky, camera motion), cornell_smoke, fog_animated, and
# the same cloud at 128^3 and 512^3 voxels. References are cached (build/reference-cache), so a rerun only
# renders the methods.
set -euo pipefail
cd "$(dirname "$0")/.."
RES="${RES:-96x54}"; FRAMES="${FRAMES:-8}"; REFERENCE_SPP="${REFERENCE_SPP:-256}"; OUT="${OUT:-build/paper-table}"
MODE="${MODE:---equal-time}"
scenes=("$@")
if [ ${#scenes[@]} -eq 0 ]; then
  for s in cloud explosion street_smoke plume cornell_smoke fog_animated cloud_128 cloud_512; do
    scenes+=("scenes/$s.json")
  done
fi
args=()
for s in "${scenes[@]}"; do args+=(--scene "$s"); done
start=$(date +%s)
build/bin/ghost-compare "${args[@]}" --graphs ghost_restir,baseline,null_scattering "$MODE" \
    --res "$RES" --frames "$FRAMES" --reference-spp "$REFERENCE_SPP" --out "$OUT" 2>&1 | tee "$OUT.log" >&2
echo "paper-table: ${#scenes[@]} scenes in $(( $(date +%s) - start )) s; report: $OUT/report.html" >&2
/usr/bin/python3 scripts/paper_table.py "$OUT/results.json"
