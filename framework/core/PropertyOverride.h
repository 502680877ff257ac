// PropertyOverride: one "--set PASS.PROPERTY=VALUE" of ghost-render and ghost-editor, applied to a graph's pass
// properties before the passes are built (RenderGraph::overrideProperty). VALUE is a JSON value (3, 1.5, true,
// "text", [1, 2]); a bare word that is not JSON is taken as a string (--set PathTracer.mis=nee).
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace ghost {

struct PropertyOverride {
    std::string pass, property;
    nlohmann::json value;
    std::string option;  // "--set PASS.PROPERTY=VALUE" as given, for messages
};

// Throws ghost::Error naming the option and the expected form on bad input.
// `optionName` is the option the text came with ("--set", "--reference-set"), for messages.
PropertyOverride parsePropertyOverride(const std::string& text, const std::string& optionName = "--set");

}  // namespace ghost
