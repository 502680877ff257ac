// GraphSweepTest: every graph in graphs/ on every shipped scene the path sampler takes (32x32, 2 frames, validation
// and synchronization validation on through GpuTest): no validation message, every marked output finite and
// non-negative, and every pass counter of trouble zero (paths cut short, non-finite samples dropped, majorant
// violations, stored targets that differ from replayed ones). New graphs and scenes are picked up by themselves;
// one test per graph (Graphs/GraphSweep.EveryShippedSceneIsClean/<graph>).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "GpuTestEnv.h"
#include "PassLibrary.h"
#include "PathTracerScenes.h"
#include "graph/GraphFile.h"

using namespace ghost;
using namespace ghost::test;
namespace fs = std::filesystem;

namespace {

// The graph files in graphs/, sorted (listed when the test binary starts, so a new graph is a new test).
std::vector<std::string> graphFiles() {
    std::vector<std::string> graphs;
    for (const auto& f : graph::graphFilesIn(fs::path(GHOST_SOURCE_DIR) / "graphs"))
        graphs.push_back(f.stem().string());
    return graphs;
}

// One test per graph (ctest runs them in parallel, each well within its timeout).
class GraphSweep : public GpuTest, public ::testing::WithParamInterface<std::string> {};

}  // namespace

TEST(GraphSweepList, TheShippedGraphsAreThere) {
    const std::vector<std::string> graphs = graphFiles();
    for (const char* name : {"baseline", "ghost_restir", "null_scattering", "reference"})
        EXPECT_NE(std::find(graphs.begin(), graphs.end(), name), graphs.end()) << name;
}

TEST_P(GraphSweep, EveryShippedSceneIsClean) {
    passes::registerBuiltinPasses();
    const fs::path file = fs::path(GHOST_SOURCE_DIR) / "graphs" / (GetParam() + ".json");
    int runs = 0;
    forEachShippedScene(32, 32, [&](Scene& scene) {
        graph::RenderGraph g = graph::loadGraph(file);
        ASSERT_FALSE(g.outputs().empty());
        GraphRender r = renderGraph(scene, g, g.outputs().front().str(), 2, 3);
        ++runs;
        expectNoTrouble(r.metrics);
        for (const auto& [name, img] : r.lastOutputs) {
            size_t bad = 0;
            for (float v : img.rgba) bad += !(std::isfinite(v) && v >= 0.f);
            EXPECT_EQ(bad, 0u) << name << ": non-finite or negative values";
        }
    });
    std::printf("[ stats    ] %s: %d scenes\n", GetParam().c_str(), runs);
}

INSTANTIATE_TEST_SUITE_P(Graphs, GraphSweep, ::testing::ValuesIn(graphFiles()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });
