// PassReference: every registered pass type with its one-line description and its declared properties (name,
// type, default, allowed values, description), read from a pass made with no properties set. It is what
// `ghost-render --list-passes --properties` prints, and README's "Pass reference" is generated from its Markdown
// (scripts/pass_docs.py; the CTest pass_docs fails when the README drifts). Each pass's PropertyList is the one
// source: nothing here, in the README or in a pass header repeats a property's description.
#pragma once

#include <string>

#include "gpu/Gpu.h"
#include "graph/PassRegistry.h"

namespace ghost::graph {

enum class ReferenceFormat { Text, Markdown };

// Throws naming the option when `name` is neither "text" nor "markdown".
ReferenceFormat parseReferenceFormat(const std::string& name, const std::string& option);

// Makes one pass of each type on `device` (passes build their kernels when made) and describes it.
std::string passReference(const PassRegistry& registry, const gpu::DevicePtr& device, ReferenceFormat format);

}  // namespace ghost::graph
