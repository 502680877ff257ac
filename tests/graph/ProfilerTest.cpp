#include <gtest/gtest.h>

#include "GpuTestEnv.h"
#include "PassLibrary.h"
#include "core/Profiler.h"
#include "graph/GraphFile.h"
#include "graph/GraphRunner.h"

using namespace ghost;
using namespace ghost::graph;

TEST(TimingStats, AreComputedCorrectly) {
    auto s = computeStats({4, 1, 3, 2});
    EXPECT_EQ(s.min, 1);
    EXPECT_EQ(s.max, 4);
    EXPECT_DOUBLE_EQ(s.mean, 2.5);
    EXPECT_DOUBLE_EQ(s.median, 2.5);
    EXPECT_NEAR(s.stdDev, std::sqrt(1.25), 1e-12);
    EXPECT_EQ(computeStats({5, 1, 3}).median, 3);
}

class ProfileCapture : public test::GpuTest {};

TEST_F(ProfileCapture, ListsEveryExecutedPassInFalcorsLayout) {
    passes::registerBuiltinPasses();
    RenderGraph g = loadGraph(std::string(GHOST_SOURCE_DIR) + "/graphs/test_pattern.json");
    Profiler profiler;
    profiler.setWarmupFrames(2);
    profiler.setMetadata("graph", g.name());
    GraphRunner runner(device, g, &profiler);
    runner.setResolution(32, 32);
    const int kFrames = 7;
    for (int f = 0; f < kFrames; ++f) runner.renderFrame();
    runner.finish();
    auto j = profiler.captureJson();
    ASSERT_TRUE(j.contains("frame_count"));
    EXPECT_EQ(j["frame_count"].get<int>(), kFrames - 2);
    ASSERT_TRUE(j["events"].is_object());
    EXPECT_EQ(j["metadata"]["graph"], "test_pattern");
    EXPECT_EQ(j["metadata"]["warmup_frames"], 2);
    for (const auto& pp : runner.plan()->passes()) {
        for (const char* kind : {"gpu_time", "cpu_time"}) {
            const std::string key = "/frame/test_pattern/" + pp.name + "/" + kind;
            SCOPED_TRACE(key);
            ASSERT_TRUE(j["events"].contains(key));
            const auto& ev = j["events"][key];
            ASSERT_TRUE(ev["records"].is_array());
            EXPECT_EQ(ev["records"].size(), size_t(kFrames - 2));
            for (const char* stat : {"min", "max", "mean", "median", "std_dev"}) EXPECT_TRUE(ev["stats"].contains(stat));
            if (device->info().timestampsSupported || std::string(kind) == "cpu_time") {
                EXPECT_GT(ev["stats"]["median"].get<double>(), 0.0);
            }
            EXPECT_LE(ev["stats"]["min"].get<double>(), ev["stats"]["median"].get<double>());
            EXPECT_LE(ev["stats"]["median"].get<double>(), ev["stats"]["max"].get<double>());
        }
    }
    // The trace has a complete event per pass per frame on the CPU row, and on the GPU row when timed.
    auto t = profiler.traceJson();
    size_t cpuSpans = 0;
    for (const auto& e : t["traceEvents"])
        if (e["ph"] == "X" && e["cat"] == "CPU (recording)") ++cpuSpans;
    EXPECT_EQ(cpuSpans, runner.plan()->passes().size() * kFrames);
}

TEST_F(ProfileCapture, EventsFollowTheGraphWhenItChanges) {
    passes::registerBuiltinPasses();
    RenderGraph g = loadGraph(std::string(GHOST_SOURCE_DIR) + "/graphs/test_pattern.json");
    Profiler profiler;
    GraphRunner runner(device, g, &profiler);
    runner.setResolution(16, 16);
    runner.renderFrame();
    runner.finish();
    profiler.clear();
    g.unmarkOutput("Blur.output");  // Blur is now culled
    for (int f = 0; f < 3; ++f) runner.renderFrame();
    runner.finish();
    auto names = profiler.eventNames();
    EXPECT_NE(std::find(names.begin(), names.end(), "/frame/test_pattern/Pattern/gpu_time"), names.end());
    EXPECT_EQ(std::find(names.begin(), names.end(), "/frame/test_pattern/Blur/gpu_time"), names.end());
}
