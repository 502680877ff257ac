// Test passes for the graph tests:
// - Probe: fields declared by its properties ({"inputs": ["a", "b?"], "outputs": ["out"], "format": "r32f",
//   "kind": "texture2D" | "buffer", "sideEffects": false}); "?" marks an optional input. It records the order in
//   which probes execute and does no GPU work.
// - HistoryProbe: counts frames per pixel through a history field (internal "count", output "output").
#pragma once

#include <string>
#include <vector>

#include "graph/PassRegistry.h"

namespace ghost::test {

std::vector<std::string>& probeLog();
void registerTestPasses(graph::PassRegistry& registry);

}  // namespace ghost::test
