#!/usr/bin/env bash
# Shows that the reference graph converges on every shipped scene (not run by CI; a few minutes on lavapipe):
# renders a long reference R (REF_FRAMES frames of graphs/reference.json, seed 1000) and two short independent
# renders A (SHORT frames) and B (4 x SHORT frames, seed 1), and prints MAPE(A, R) and MAPE(B, R) from the
# ErrorMeasure pass. For a converging (unbiased) estimator the error falls roughly as 1/sqrt(samples): with the
# defaults the expected ratio MAPE(A)/MAPE(B) is about 1.8; a ratio near 1 means the renders do not converge to
# the same image.
#   usage: [SCENES="scenes/a.json ..."] scripts/check-convergence.sh [RES] [SHORT] [REF_FRAMES]   (defaults 32x32 2 32)
set -euo pipefail
cd "$(dirname "$0")/.."
RES="${1:-32x32}"; SHORT="${2:-2}"; REF_FRAMES="${3:-32}"
BIN=build/bin/ghost-render
OUT="${OUT:-build/convergence}"
mkdir -p "$OUT"
printf "| scene | MAPE %s frames | MAPE %s frames | ratio |\n|---|---|---|---|\n" "$SHORT" "$((4 * SHORT))"
for scene in ${SCENES:-scenes/*.json}; do
  name=$(basename "$scene" .json)
  "$BIN" --scene "$scene" --graph graphs/reference.json --frames "$REF_FRAMES" --res "$RES" --seed 1000 --time 0 \
      --out "$OUT/$name/ref" > "$OUT/$name.ref.log" 2>&1
  ref="$OUT/$name/ref/Accumulate.output.exr"
  # The reference graph with an ErrorMeasure against the long render.
  python3 - "$ref" "$OUT/$name/measure.json" <<'PY'
import json, sys
g = json.load(open("graphs/reference.json"))
g["name"] = "convergence"
g["passes"].append({"name": "Error", "type": "ErrorMeasure", "properties": {"referenceFile": sys.argv[1]}})
g["edges"].append({"from": "Accumulate.output", "to": "Error.input"})
g["outputs"] = ["Error.error"]
open(sys.argv[2], "w").write(json.dumps(g, indent=2, sort_keys=True) + "\n")
PY
  mape() { "$BIN" --scene "$scene" --graph "$OUT/$name/measure.json" --frames "$1" --res "$RES" --seed 1 --time 0 \
              --out "$OUT/$name/m$1" 2> /dev/null | sed -n 's/^Error.mape = //p'; }
  a=$(mape "$SHORT"); b=$(mape "$((4 * SHORT))")
  printf "| %s | %s | %s | %s |\n" "$name" "$a" "$b" "$(python3 -c "print(f'{$a/$b:.2f}')")"
done
