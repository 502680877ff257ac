// Test passes for the graph tests:
// - Probe: fields declared by its properties ({"inputs": ["a", "b?"], "outputs": ["out"], "format": "r32f",
//   "kind": "texture2D" | "buffer", "sideEffects": false}); "?" marks an optional input. It records the order in
//   which probes execute and does no GPU work.
// - HistoryProbe: counts frames per pixel through a history field (internal "count", output "output").
// - HistoryRead + Ema: the two ends of a feedback loop through a history edge. HistoryRead's input "prev" (rgba32f)
//   is meant to be fed by a history edge; its output "out" is (valid ? prev.x : 0, valid, prev.x, 0). Ema's
//   output "ema" is (1 - alpha) * in.x + alpha * x (properties alpha 0.25, x 1).
#pragma once

#include <string>
#include <vector>

#include "graph/PassRegistry.h"

namespace ghost::test {

std::vector<std::string>& probeLog();
void registerTestPasses(graph::PassRegistry& registry);

}  // namespace ghost::test
