#include <cmath>

#include "GpuTestEnv.h"
#include "gpu/Buffer.h"
#include "gpu/CommandList.h"
#include "gpu/ComputePipeline.h"
#include "gpu/GpuTimer.h"
#include "gpu/ShaderVars.h"

using namespace ghost;
using namespace ghost::test;

class Timer : public GpuTest {};

TEST_F(Timer, TimestampsGiveOrderedPositiveDurations) {
    if (!device->info().timestampsSupported) GTEST_SKIP() << "device has no timestamps";
    auto p = gpu::ComputePipeline::create(device, {testShaderDir() / "busy.comp"});
    auto data = device->createBuffer({4096 * 4, gpu::MemoryType::DeviceLocal, "busy"});
    {
        auto c = device->createCommandList("init");
        c->fillBuffer(*data, 0);
        device->submitAndWait(*c);
    }
    const uint32_t kScopes = 3, kFrames = 6;
    gpu::GpuTimer timer(device, kScopes, 3);
    std::vector<gpu::GpuTimer::FrameTimes> results;
    std::vector<std::unique_ptr<gpu::CommandList>> lists;
    for (int i = 0; i < 2; ++i) lists.push_back(device->createCommandList("frame" + std::to_string(i)));
    for (uint32_t f = 0; f < kFrames; ++f) {
        auto& cmd = *lists[f % 2];
        cmd.reset();  // waits for the frame that used this list two frames ago
        timer.beginFrame(cmd);
        // Scope s does (s+1) times the work of scope 0; scope 2 is skipped on odd frames.
        for (uint32_t s = 0; s < kScopes; ++s) {
            if (s == 2 && f % 2) continue;
            gpu::ShaderVars v(p);
            v["Data"] = data;
            v["pc"]["iterations"] = 2000u * (s + 1);
            timer.begin(cmd, s);
            cmd.dispatchThreads(v, 4096);
            timer.end(cmd, s);
        }
        timer.endFrame(cmd);
        device->submit(cmd);
        for (auto& r : timer.collect()) results.push_back(r);
    }
    for (auto& r : timer.flush()) results.push_back(r);
    ASSERT_EQ(results.size(), kFrames);
    for (uint32_t f = 0; f < kFrames; ++f) {
        EXPECT_EQ(results[f].frame, f) << "frames out of order";
        EXPECT_GT(results[f].ms[0], 0.0);
        EXPECT_GT(results[f].ms[1], 0.0);
        if (f % 2) EXPECT_TRUE(std::isnan(results[f].ms[2])) << "an unrecorded scope must read as NaN";
        else EXPECT_GT(results[f].ms[2], 0.0);
    }
    // More work takes longer: compare medians over frames so one noisy frame cannot fail it.
    std::vector<double> s0, s1;
    for (auto& r : results) s0.push_back(r.ms[0]), s1.push_back(r.ms[1]);
    std::sort(s0.begin(), s0.end());
    std::sort(s1.begin(), s1.end());
    EXPECT_GT(s1[kFrames / 2], s0[kFrames / 2]);
}

TEST_F(Timer, CollectNeverReturnsAFrameBeforeItRan) {
    if (!device->info().timestampsSupported) GTEST_SKIP() << "device has no timestamps";
    // Latency 2: frame 2 reuses frame 0's queries. Before frame 2 is submitted, collect() must not mistake frame
    // 0's old results for frame 2's.
    gpu::GpuTimer timer(device, 1, 2);
    auto cmd = device->createCommandList("early");
    uint64_t collected = 0;
    for (int f = 0; f < 2; ++f) {
        cmd->reset();
        timer.beginFrame(*cmd);
        timer.begin(*cmd, 0);
        cmd->fillBuffer(*device->createBuffer({1024, gpu::MemoryType::DeviceLocal, "x"}), 0);
        timer.end(*cmd, 0);
        timer.endFrame(*cmd);
        device->submitAndWait(*cmd);
        collected += timer.collect().size();
    }
    EXPECT_EQ(collected, 2u);
    cmd->reset();
    timer.beginFrame(*cmd);
    timer.begin(*cmd, 0);
    timer.end(*cmd, 0);
    EXPECT_TRUE(timer.collect().empty()) << "returned a frame that has not run";
    timer.endFrame(*cmd);
    EXPECT_TRUE(timer.collect().empty()) << "returned a frame that was not submitted";
    device->submit(*cmd);
    cmd->wait();
    auto late = timer.collect();
    ASSERT_EQ(late.size(), 1u);
    EXPECT_EQ(late[0].frame, 2u);
}
