// ghost-editor: the interactive editor (see Editor.h). Every graph file given with --graph (default: all of
// graphs/) is one entry of the graph selector; each compiles the first time it is selected.
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "PassLibrary.h"
#include "core/Error.h"
#include "core/Log.h"
#include "editor/Editor.h"
#include "editor/GraphRenderer.h"
#include "graph/GraphFile.h"

using namespace ghost;
using namespace ghost::editor;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> defaultGraphFiles() {
    std::vector<std::string> files;
    for (const auto& f : graph::graphFilesIn(fs::path(GHOST_SOURCE_DIR) / "graphs")) files.push_back(f.string());
    // Open on the Null-Scattering graph, the cheapest complete method (a ReSTIR graph traces several paths per
    // pixel, slow on a CPU device); the others compile when first chosen.
    auto ns = std::find_if(files.begin(), files.end(), [](const std::string& f) { return fs::path(f).stem() == "null_scattering"; });
    if (ns != files.end()) std::rotate(files.begin(), ns, ns + 1);
    return files;
}

// Each --set applies to every graph that has its pass; one that matches no graph is an error listing the passes.
void applyPropertySets(const std::vector<PropertyOverride>& sets, std::vector<graph::RenderGraph*> graphs) {
    for (const auto& s : sets) {
        bool applied = false;
        std::string passes;
        for (auto* g : graphs) {
            if (g->findPass(s.pass)) {
                g->overrideProperty(s);
                applied = true;
            }
            passes += (passes.empty() ? "" : "; ") + g->label() + ": " + g->passNames();
        }
        if (!applied) fail(s.option, ": no graph has a pass '", s.pass, "' (", passes, ")");
    }
}

std::vector<RendererEntry> graphEntries(const std::vector<std::string>& files,
                                        const std::vector<PropertyOverride>& sets) {
    std::vector<RendererEntry> entries;
    std::vector<std::shared_ptr<graph::RenderGraph>> graphs;
    for (const auto& file : files) {
        // Load now so a bad file fails at start with its message; the copy in the factory is the one shown.
        auto graph = std::make_shared<graph::RenderGraph>(graph::loadGraph(file));
        graphs.push_back(graph);
        for (const auto& e : entries)
            if (e.name == graph->name())
                fail("graph '", file, "': another graph file is also named '", graph->name(), "'");
        entries.push_back({graph->name(), graph->description(), [graph](gpu::DevicePtr d, Scene* scene) {
                               return std::make_unique<GraphRenderer>(std::move(d), std::move(*graph), scene);
                           }});
    }
    std::vector<graph::RenderGraph*> raw;
    for (auto& g : graphs) raw.push_back(g.get());
    applyPropertySets(sets, raw);
    return entries;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        auto options = parseEditorOptions(argc, argv);
        if (!options) return 0;
        passes::registerBuiltinPasses();
        auto files = options->graphFiles.empty() ? defaultGraphFiles() : options->graphFiles;
        if (files.empty()) fail("no graph files (give --graph FILE)");
        auto renderers = graphEntries(files, options->propertySets);
        if (options->sceneFile.empty() && !options->noScene) {
            const fs::path def = fs::path(GHOST_SOURCE_DIR) / "scenes/default.json";
            if (fs::exists(def)) options->sceneFile = def.string();
        }
        if (options->listGraphs) {
            for (const auto& r : renderers) std::printf("%-20s %s\n", r.name.c_str(), r.description.c_str());
            return 0;
        }
        Editor editor(*options, std::move(renderers));
        return editor.run();
    } catch (const Error& e) {
        std::fprintf(stderr, "ghost-editor: %s\n", e.what());
        return 1;
    } catch (const std::exception& e) {  // a failure without a message of ours: still an error, never an abort
        std::fprintf(stderr, "ghost-editor: unexpected error: %s\n", e.what());
        return 1;
    }
}
