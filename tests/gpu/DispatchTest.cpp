#include <cmath>

#include "GpuTestEnv.h"
#include "core/Log.h"
#include "gpu/Buffer.h"
#include "gpu/CommandList.h"
#include "gpu/ComputePipeline.h"
#include "gpu/ShaderVars.h"
#include "gpu/Texture.h"

using namespace ghost;
using namespace ghost::test;

namespace {

uint32_t patternValue(uint32_t x, uint32_t y, uint32_t seed, uint32_t scale) { return x * 1000u + y * 7u + seed * scale; }

struct Vec2u {
    uint32_t x, y;
};

}  // namespace

class Dispatch : public GpuTest {};

TEST_F(Dispatch, WritesAKnownPatternThatReadsBackExactly) {
    const uint32_t W = 37, H = 23, seed = 11, scale = 3;  // not multiples of the 8x8 workgroup
    auto p = gpu::ComputePipeline::create(
        device, {testShaderDir() / "pattern.comp", {{"SCALE", std::to_string(scale) + "u"}}, {testShaderDir() / "include"}, true});
    gpu::TextureDesc td;
    td.width = W;
    td.height = H;
    td.format = gpu::Format::RGBA32Float;
    td.name = "pattern";
    auto image = device->createTexture(td);
    auto values = device->createBuffer({W * H * 4, gpu::MemoryType::DeviceLocal, "values"});

    gpu::ShaderVars vars(p);
    vars["gOutput"] = image;
    vars["gValues"] = values;
    vars["gParams"]["size"] = Vec2u{W, H};
    vars["gParams"]["offset"] = 0.5f;
    vars["gParams"]["seed"] = seed;
    vars["pc"]["scale"] = 2.0f;
    auto cmd = device->createCommandList("pattern");
    cmd->dispatchThreads(vars, W, H);
    device->submitAndWait(*cmd);

    auto texels = device->readback(*image);
    auto ints = device->readback(*values);
    const float* f = reinterpret_cast<const float*>(texels.data());
    const uint32_t* u = reinterpret_cast<const uint32_t*>(ints.data());
    for (uint32_t y = 0; y < H; ++y)
        for (uint32_t x = 0; x < W; ++x) {
            const uint32_t v = patternValue(x, y, seed, scale);
            const float* t = f + (y * W + x) * 4;
            ASSERT_EQ(u[y * W + x], v) << x << "," << y;
            ASSERT_EQ(t[0], float(x));
            ASSERT_EQ(t[1], float(y));
            ASSERT_EQ(t[2], 0.5f);
            ASSERT_EQ(t[3], 2.0f * float(v));
        }
}

namespace {

struct Chain {
    gpu::DevicePtr device;
    gpu::ComputePipelinePtr pipeline;
    gpu::BufferPtr bufA, bufB;
    gpu::TexturePtr imgA, imgB;
    static constexpr uint32_t kWidth = 16, kCount = 16 * 16;

    explicit Chain(gpu::DevicePtr d) : device(std::move(d)) {
        pipeline = gpu::ComputePipeline::create(device, {testShaderDir() / "chain.comp"});
        bufA = device->createBuffer({kCount * 4, gpu::MemoryType::DeviceLocal, "chainA"});
        bufB = device->createBuffer({kCount * 4, gpu::MemoryType::DeviceLocal, "chainB"});
        gpu::TextureDesc td;
        td.width = kWidth;
        td.height = kCount / kWidth;
        td.format = gpu::Format::R32Float;
        td.name = "chainImageA";
        imgA = device->createTexture(td);
        td.name = "chainImageB";
        imgB = device->createTexture(td);
    }
    void step(gpu::CommandList& cmd, gpu::BufferPtr src, gpu::BufferPtr dst, gpu::TexturePtr srcImg,
              gpu::TexturePtr dstImg, uint32_t mul, uint32_t add) {
        gpu::ShaderVars v(pipeline);
        v["Src"] = src;
        v["Dst"] = dst;
        v["gSrcImage"] = srcImg;
        v["gDstImage"] = dstImg;
        v["pc"]["count"] = kCount;
        v["pc"]["mul"] = mul;
        v["pc"]["add"] = add;
        v["pc"]["width"] = kWidth;
        cmd.dispatchThreads(v, kCount);
    }
    // A = i; B = A*2+1; A = B*3+2; B = A*1+5, all in one command list, buffers and images alike.
    void record(gpu::CommandList& cmd) {
        std::vector<uint32_t> init(kCount);
        std::vector<float> initF(kCount);
        for (uint32_t i = 0; i < kCount; ++i) init[i] = i, initF[i] = float(i);
        cmd.uploadBuffer(*bufA, init.data(), init.size() * 4);
        cmd.uploadTexture(*imgA, initF.data(), initF.size() * 4);
        step(cmd, bufA, bufB, imgA, imgB, 2, 1);
        step(cmd, bufB, bufA, imgB, imgA, 3, 2);
        step(cmd, bufA, bufB, imgA, imgB, 1, 5);
    }
    static uint32_t expected(uint32_t i) { return ((i * 2 + 1) * 3 + 2) * 1 + 5; }
};

}  // namespace

TEST_F(Dispatch, WriteReadWriteChainIsCorrectWithZeroValidationMessages) {
    Chain chain(device);
    auto cmd = device->createCommandList("chain");
    chain.record(*cmd);
    // Each step needs barriers on its inputs (RAW) and outputs (WAR/WAW); none may be skipped.
    EXPECT_GE(cmd->barrierCount(), 3u * 2u);
    device->submitAndWait(*cmd);
    auto b = device->readback(*chain.bufB);
    auto img = device->readback(*chain.imgB);
    for (uint32_t i = 0; i < Chain::kCount; ++i) {
        ASSERT_EQ(reinterpret_cast<const uint32_t*>(b.data())[i], Chain::expected(i)) << i;
        ASSERT_EQ(reinterpret_cast<const float*>(img.data())[i], float(Chain::expected(i))) << i;
    }
}

TEST_F(Dispatch, ReadAfterReadNeedsNoBarrier) {
    Chain chain(device);
    auto cmd = device->createCommandList("rar");
    std::vector<uint32_t> init(Chain::kCount, 1);
    cmd->uploadBuffer(*chain.bufA, init.data(), init.size() * 4);
    chain.step(*cmd, chain.bufA, chain.bufB, chain.imgA, chain.imgB, 1, 0);
    const uint32_t before = cmd->barrierCount();
    // Same inputs read again; only the outputs (write-after-write) need barriers.
    chain.step(*cmd, chain.bufA, chain.bufB, chain.imgA, chain.imgB, 1, 0);
    EXPECT_EQ(cmd->barrierCount() - before, 2u);
    device->submitAndWait(*cmd);
}

TEST_F(Dispatch, SynchronizationValidationCatchesAMissingBarrier) {
    // Shows that the zero-message result above means something: with the tracker off, the layer reports hazards.
    expectValidationMessages = true;
    const uint64_t before = device->validationMessageCount();
    log::Level saved = log::level();
    Chain chain(device);
    auto cmd = device->createCommandList("no-barriers");
    chain.record(*cmd);  // uploads and first use keep their barriers (layout transitions)
    cmd->setAutomaticBarriers(false);
    chain.step(*cmd, chain.bufB, chain.bufA, chain.imgB, chain.imgA, 1, 0);  // reads B right after it was written
    device->submitAndWait(*cmd);
    log::setLevel(saved);
    EXPECT_GT(device->validationMessageCount(), before) << "synchronization validation did not report the hazard";
}

TEST_F(Dispatch, SamplesA3DTextureThroughACombinedSampler) {
    const uint32_t N = 8;
    auto p = gpu::ComputePipeline::create(device, {testShaderDir() / "sample.comp"});
    gpu::TextureDesc td;
    td.type = gpu::TextureType::Texture3D;
    td.width = td.height = td.depth = N;
    td.format = gpu::Format::R32Float;
    td.name = "volume";
    auto vol = device->createTexture(td);
    std::vector<float> voxels(N * N * N);
    for (uint32_t i = 0; i < voxels.size(); ++i) voxels[i] = float(i % 97) * 0.5f;
    device->upload(*vol, voxels.data(), voxels.size() * 4);
    auto out = device->createBuffer({N * N * N * 4, gpu::MemoryType::DeviceLocal, "sampled"});
    gpu::ShaderVars vars(p);
    vars["gVolume"] = vol;
    vars["gVolume"] = device->createSampler({gpu::Filter::Nearest});
    vars["Out"] = out;
    vars["pc"]["size"] = N;
    auto cmd = device->createCommandList("sample");
    cmd->dispatchThreads(vars, N, N, N);
    device->submitAndWait(*cmd);
    auto back = device->readback(*out);
    for (uint32_t i = 0; i < voxels.size(); ++i)  // voxel centres with nearest filtering return the voxel exactly
        ASSERT_EQ(reinterpret_cast<const float*>(back.data())[i], voxels[i]) << i;
}
