// GpuReadback: copies of a device buffer read on the CPU without stalling: latest() only ever returns completed
// copies, read() waits for the newest submitted one and skips a copy still being recorded.
#include <gtest/gtest.h>

#include "GpuTestEnv.h"
#include "gpu/Gpu.h"

using namespace ghost;
using namespace ghost::test;

class Readback : public GpuTest {};

TEST_F(Readback, ReadWaitsOnlyForSubmittedCopiesAndLatestNeverWaits) {
    gpu::GpuReadback<uint32_t> rb(device, 3, "test.readback");
    EXPECT_FALSE(rb.read().valid) << "nothing recorded yet";
    EXPECT_EQ(rb.latest().values, (std::vector<uint32_t>{0, 0, 0}));

    auto a = device->createCommandList("a"), b = device->createCommandList("b");
    a->fillBuffer(*rb.buffer(), 7);
    rb.record(*a, 1);
    device->submitAndWait(*a);
    EXPECT_TRUE(rb.latest().valid);
    EXPECT_EQ(rb.latest().tag, 1u);
    EXPECT_EQ(rb.latest().values, (std::vector<uint32_t>{7, 7, 7}));

    // Frame 2: slow work before the copy. While it is only recorded, read() gives frame 1 without waiting.
    auto busy = gpu::ComputePipeline::create(device, {testShaderDir() / "busy.comp"});
    auto data = device->createBuffer({4096 * 4, gpu::MemoryType::DeviceLocal, "busy"});
    b->fillBuffer(*data, 0);
    gpu::ShaderVars v(busy);
    v["Data"] = data;
    v["pc"]["iterations"] = 20000u;
    b->dispatchThreads(v, 4096);
    b->fillBuffer(*rb.buffer(), 9);
    rb.record(*b, 2);
    EXPECT_EQ(rb.read().tag, 1u) << "a copy in a list not yet submitted must be skipped, not waited for";
    device->submit(*b);
    const uint64_t seen = rb.latest().tag;
    if (!b->isComplete()) {  // (on lavapipe the busy kernel is still running here)
        EXPECT_EQ(seen, 1u) << "latest() returned a copy whose submission had not completed";
    }
    EXPECT_EQ(rb.read().tag, 2u) << "read() waits for the newest submitted copy";
    EXPECT_TRUE(b->isComplete());
    EXPECT_EQ(rb.read().values, (std::vector<uint32_t>{9, 9, 9}));
}

TEST_F(Readback, RingKeepsTheNewestAcrossAlternatingListsAndResizeForgets) {
    gpu::GpuReadback<float> rb(device, 2, "test.ring");
    std::unique_ptr<gpu::CommandList> lists[2] = {device->createCommandList("f0"), device->createCommandList("f1")};
    for (uint32_t f = 1; f <= 9; ++f) {  // more frames than the ring has copies
        auto& cmd = *lists[f % 2];
        cmd.reset();  // waits for this list's previous frame, as GraphRunner does
        const float value = float(f) * 1.5f;
        uint32_t bits;
        std::memcpy(&bits, &value, 4);
        cmd.fillBuffer(*rb.buffer(), bits);
        rb.record(cmd, f);
        device->submit(cmd);
        const auto& s = rb.latest();
        if (s.valid) {
            EXPECT_EQ(s.values[0], float(s.tag) * 1.5f) << "a copy must match its own frame";
        }
    }
    const auto& last = rb.read();
    EXPECT_EQ(last.tag, 9u);
    EXPECT_EQ(last.values, (std::vector<float>{13.5f, 13.5f}));
    rb.resize(5);
    EXPECT_EQ(rb.count(), 5u);
    EXPECT_FALSE(rb.latest().valid) << "copies of the old size are forgotten";
    EXPECT_EQ(rb.buffer()->size(), 5u * sizeof(float));
}
