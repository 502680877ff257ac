// GraphSweepTest: every graph in graphs/ on every shipped scene the path sampler takes (32x32, 2 frames, validation
// and synchronization validation on through GpuTest): no validation message, every marked output finite and
// non-negative, and every pass counter of trouble zero (paths cut short, non-finite samples dropped, majorant
// violations, stored targets that differ from replayed ones). New graphs and scenes are picked up by themselves.
#include <gtest/gtest.h>

#include <cmath>

#include "GpuTestEnv.h"
#include "PassLibrary.h"
#include "PathTracerScenes.h"
#include "graph/GraphFile.h"

using namespace ghost;
using namespace ghost::test;
namespace fs = std::filesystem;

namespace {

class GraphSweep : public GpuTest {};

}  // namespace

TEST_F(GraphSweep, EveryGraphOnEveryShippedSceneIsClean) {
    passes::registerBuiltinPasses();
    std::vector<fs::path> graphs;
    for (const auto& entry : fs::directory_iterator(fs::path(GHOST_SOURCE_DIR) / "graphs"))
        if (entry.path().extension() == ".json") graphs.push_back(entry.path());
    std::sort(graphs.begin(), graphs.end());
    ASSERT_GE(graphs.size(), 4u);
    int runs = 0;
    forEachShippedScene(32, 32, [&](Scene& scene) {
        for (const fs::path& file : graphs) {
            SCOPED_TRACE(file.filename().string());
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
        }
    });
    std::printf("[ stats    ] %d graph x scene runs\n", runs);
}
