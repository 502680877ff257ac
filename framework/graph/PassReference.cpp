// PassReference: the pass types and their properties, as text or Markdown (see PassReference.h).
#include "graph/PassReference.h"

#include "core/Error.h"
#include "core/Properties.h"

namespace ghost::graph {

namespace {

// A Markdown table cell: one line, no column break.
std::string cell(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '|')
            out += "\\|";
        else
            out += c == '\n' ? ' ' : c;
    }
    return out;
}

void describeText(std::string& out, const PassInfo& info, const PropertyList& list) {
    out += info.type + ": " + info.description + "\n";
    if (list.declared().empty()) out += "  (no properties)\n";
    for (const auto& p : list.declared()) {
        out += "  " + p.name() + ": " + p.summary() + "\n";
        if (!p.description().empty()) out += "      " + p.description() + "\n";
    }
}

void describeMarkdown(std::string& out, const PassInfo& info, const PropertyList& list) {
    out += "### `" + info.type + "`\n\n" + info.description + "\n\n";
    if (list.declared().empty()) {
        out += "No properties.\n";
        return;
    }
    out += "| property | type | default | allowed | description |\n| --- | --- | --- | --- | --- |\n";
    for (const auto& p : list.declared()) {
        const std::string def = p.defaultValue().empty() ? "unset" : "`" + cell(p.defaultValue()) + "`";
        out += "| `" + p.name() + "` | " + p.typeName() + " | " + def + " | " + cell(p.allowed()) + " | " +
               cell(p.description()) + " |\n";
    }
}

}  // namespace

ReferenceFormat parseReferenceFormat(const std::string& name, const std::string& option) {
    if (name == "text") return ReferenceFormat::Text;
    if (name == "markdown") return ReferenceFormat::Markdown;
    fail("option ", option, ": expected text or markdown, got '", name, "'");
}

std::string passReference(const PassRegistry& registry, const gpu::DevicePtr& device, ReferenceFormat format) {
    std::string out;
    for (const PassInfo& info : registry.list()) {
        if (!out.empty()) out += "\n";
        const std::unique_ptr<RenderPass> pass = info.factory(device, Properties());
        if (format == ReferenceFormat::Markdown)
            describeMarkdown(out, info, pass->propertyList());
        else
            describeText(out, info, pass->propertyList());
    }
    return out;
}

}  // namespace ghost::graph
