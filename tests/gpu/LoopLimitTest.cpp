// LoopLimitTest: measures the driver's silent loop limit and shows that shaders/limits.glsl records it. lavapipe
// (gallivm) stops a top-level loop once about 65535 iterations of the loops nested in it are spent, without an
// error; checkDriverLoopLimit's canary loop then runs short and notes kCutLoop. On every device: the cut is noted
// exactly when iterations went missing, and a loop nest under the limit runs in full.
#include <gtest/gtest.h>

#include <cstring>

#include "GpuTestEnv.h"
#include "gpu/Buffer.h"
#include "gpu/CommandList.h"
#include "gpu/ComputePipeline.h"
#include "gpu/ShaderVars.h"

using namespace ghost;
using namespace ghost::test;

namespace {

constexpr uint32_t kCutLoop = 16;  // shaders/limits.glsl

struct LoopRun {
    uint32_t total = 0, cuts = 0;
};

LoopRun runLoops(const gpu::DevicePtr& device, uint32_t outer, uint32_t inner) {
    auto p = gpu::ComputePipeline::create(device, {testShaderDir() / "loopLimit.comp", {}, {std::filesystem::path(GHOST_SOURCE_DIR) / "shaders"}, true});
    auto out = device->createBuffer({16, gpu::MemoryType::DeviceLocal, "loop counts"});
    gpu::ShaderVars vars(p);
    vars["Out"] = out;
    vars["pc"]["outer"] = outer;
    vars["pc"]["inner"] = inner;
    auto cmd = device->createCommandList("loop limit");
    cmd->dispatchThreads(vars, 1);
    device->submitAndWait(*cmd);
    auto bytes = device->readback(*out);
    LoopRun r;
    std::memcpy(&r.total, bytes.data(), 4);
    std::memcpy(&r.cuts, bytes.data() + 4, 4);

    return r;
}

}  // namespace

class LoopLimit : public GpuTest {};

TEST_F(LoopLimit, TheDriversCutIsRecordedAndLoopsUnderItRunInFull) {
    const LoopRun small = runLoops(device, 2, 20000);
    EXPECT_EQ(small.total, 40000u) << "a loop nest of 40000 iterations must run in full";
    EXPECT_EQ(small.cuts, 0u);

    const LoopRun big = runLoops(device, 2, 40000);
    std::printf("[ stats    ] %s: 2 x 40000 nested iterations ran %u, cuts noted 0x%x\n", device->info().name.c_str(),
                big.total, big.cuts);
    EXPECT_EQ(big.total < 80000u, (big.cuts & kCutLoop) != 0) << "a cut must be recorded exactly when iterations are missing";
    if (device->info().loopLimiter) {
        // The measured limit: 65535 iterations of everything nested in a top-level loop (give or take the outer
        // loop's own iterations).
        EXPECT_LT(big.total, 80000u) << "lavapipe no longer cuts loops: limits.glsl's note can go";
        EXPECT_NEAR(double(big.total), 65535.0, 16.0);
    }
}
