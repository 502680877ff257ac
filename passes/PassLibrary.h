// PassLibrary: registers every built-in pass type with a registry.
#pragma once

#include "graph/PassRegistry.h"

namespace ghost::passes {

void registerBuiltinPasses(graph::PassRegistry& registry = graph::PassRegistry::global());

}  // namespace ghost::passes
