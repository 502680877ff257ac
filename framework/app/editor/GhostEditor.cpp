// ghost-editor: the interactive editor (see Editor.h). Registers the graphs it can show and runs the window.
// Until framework/graph lands, the graphs are two procedural test patterns (TestPatternRenderer).
#include <cstdio>

#include "core/Error.h"
#include "core/Log.h"
#include "editor/Editor.h"
#include "editor/TestPatternRenderer.h"

using namespace ghost;
using namespace ghost::editor;

namespace {

std::vector<RendererEntry> availableRenderers() {
    std::vector<RendererEntry> entries;
    entries.push_back({"test-pattern", "procedural test pattern: warm palette, checkerboard", [](gpu::DevicePtr d) {
                           return std::make_unique<TestPatternRenderer>(std::move(d), "test-pattern", 0);
                       }});
    entries.push_back({"test-pattern-cool", "procedural test pattern: cool palette, rings", [](gpu::DevicePtr d) {
                           return std::make_unique<TestPatternRenderer>(std::move(d), "test-pattern-cool", 1);
                       }});
    return entries;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        auto options = parseEditorOptions(argc, argv);
        if (!options) return 0;
        auto renderers = availableRenderers();
        if (options->listGraphs) {
            for (const auto& r : renderers) std::printf("%-20s %s\n", r.name.c_str(), r.description.c_str());
            return 0;
        }
        Editor editor(*options, std::move(renderers));
        return editor.run();
    } catch (const Error& e) {
        std::fprintf(stderr, "ghost-editor: %s\n", e.what());
        return 1;
    }
}
