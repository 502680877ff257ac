// The image passes: Accumulate, ToneMapper, ErrorMeasure, on small graphs with a known source.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "Accumulate/Accumulate.h"
#include "ErrorMeasure/ErrorMeasure.h"
#include "GpuTestEnv.h"
#include "PassLibrary.h"
#include "core/Image.h"
#include "graph/GraphRunner.h"

using namespace ghost;
using namespace ghost::graph;
namespace fs = std::filesystem;

namespace {

// Writes base + step * frame (frame = the plan's frame index), NaN on nanFrame.
class FrameSource : public RenderPass {
public:
    FrameSource(gpu::DevicePtr d, const Properties& p) : RenderPass(std::move(d)) {
        mProperties.add("base", mBase, "value on frame 0");
        mProperties.add("step", mStep, "added per frame");
        mProperties.add("nanFrame", mNanFrame, "the frame that writes NaN");
        mProperties.read(p);
        mKernel = gpu::ComputePipeline::create(mDevice, {fs::path(GHOST_SOURCE_DIR) / "tests/passes/kernels/FrameSource.comp"});
    }
    std::string type() const override { return "FrameSource"; }
    RenderPassReflection reflect(const CompileData&) const override {
        RenderPassReflection r;
        r.addOutput("output", "").texture2D().format(gpu::Format::RGBA32Float);
        return r;
    }
    void execute(RenderContext& ctx, const RenderData& data) override {
        gpu::ShaderVars v(mKernel);
        v["gOutput"] = data.texture("output");
        uint32_t size[2] = {data.outputWidth(), data.outputHeight()};
        v["pc"]["size"] = size;
        v["pc"]["base"] = mBase;
        v["pc"]["step"] = mStep;
        v["pc"]["frame"] = uint32_t(ctx.frame);
        v["pc"]["nanFrame"] = mNanFrame;
        ctx.cmd->dispatchThreads(v, data.outputWidth(), data.outputHeight());
    }

private:
    float mBase = 0.f, mStep = 1.f;
    uint32_t mNanFrame = UINT32_MAX;
    gpu::ComputePipelinePtr mKernel;
};

class Passes : public test::GpuTest {
protected:
    void SetUp() override {
        GpuTest::SetUp();
        passes::registerBuiltinPasses();
        PassRegistry::global().add<FrameSource>("FrameSource", "test source");
    }
    RenderGraph sourceInto(const std::string& type, Properties sourceProps, Properties props) {
        RenderGraph g("t");
        g.addPass("Src", "FrameSource", std::move(sourceProps));
        g.addPass("P", type, std::move(props));
        g.addEdge("Src.output", "P.input");
        return g;
    }
};

Properties props(std::initializer_list<std::pair<const char*, nlohmann::json>> kv) {
    Properties p;
    for (const auto& [k, v] : kv) p.set(k, v);
    return p;
}

}  // namespace

TEST_F(Passes, AccumulateIsTheRunningMeanAndRestartsWithHistory) {
    RenderGraph g = sourceInto("Accumulate", props({{"step", 1.0}}), {});
    g.markOutput("P.output");
    GraphRunner runner(device, g);
    runner.setResolution(5, 4);
    for (int f = 0; f < 5; ++f) runner.renderFrame();
    Image img = runner.readOutput("P.output");
    EXPECT_FLOAT_EQ(img.pixel(4, 3)[0], 2.f);  // mean of 0..4
    EXPECT_FLOAT_EQ(img.pixel(0, 0)[2], 6.f);  // 3 * 2
    EXPECT_EQ(static_cast<passes::Accumulate*>(g.passInstance("P"))->accumulatedFrames(), 5u);
    // A reset (camera move, graph switch) restarts: the source's frame counter restarts too.
    runner.resetHistory();
    for (int f = 0; f < 3; ++f) runner.renderFrame();
    EXPECT_FLOAT_EQ(runner.readOutput("P.output").pixel(1, 1)[0], 1.f);  // mean of 0..2
}

TEST_F(Passes, AccumulateRestartsOnMotionWithoutResettingHistory) {
    RenderGraph g = sourceInto("Accumulate", props({{"step", 1.0}}), {});
    g.markOutput("P.output");
    GraphRunner runner(device, g);
    runner.setResolution(4, 4);
    for (int f = 0; f < 5; ++f) runner.renderFrame();
    // Motion restarts the mean, but the plan's history (and so the source's frame index) goes on: 5, 6, 7.
    runner.restartAccumulation();
    for (int f = 0; f < 3; ++f) runner.renderFrame();
    EXPECT_FLOAT_EQ(runner.readOutput("P.output").pixel(2, 2)[0], 6.f);
    auto* acc = static_cast<passes::Accumulate*>(g.passInstance("P"));
    EXPECT_EQ(acc->accumulatedFrames(), 3u);
    EXPECT_EQ(acc->metrics().at("frames"), 3.0);
    EXPECT_TRUE(runner.plan()->historyValid());
}

TEST_F(Passes, AccumulateFixedStopsAfterNFramesAndOffPassesThrough) {
    RenderGraph g = sourceInto("Accumulate", props({{"step", 1.0}}), props({{"mode", "fixed"}, {"frames", 3}}));
    g.markOutput("P.output");
    GraphRunner runner(device, g);
    runner.setResolution(4, 4);
    for (int f = 0; f < 6; ++f) runner.renderFrame();
    EXPECT_FLOAT_EQ(runner.readOutput("P.output").pixel(2, 2)[0], 1.f);  // mean of 0..2, frozen

    RenderGraph off = sourceInto("Accumulate", props({{"step", 1.0}}), props({{"mode", "off"}}));
    off.markOutput("P.output");
    GraphRunner r2(device, off);
    r2.setResolution(4, 4);
    for (int f = 0; f < 4; ++f) r2.renderFrame();
    EXPECT_FLOAT_EQ(r2.readOutput("P.output").pixel(2, 2)[0], 3.f);  // the last frame itself
}

TEST_F(Passes, AccumulateDiscardsAndCountsNonFiniteSamples) {
    RenderGraph g = sourceInto("Accumulate", props({{"step", 1.0}, {"nanFrame", 1}}), {});
    g.markOutput("P.output");
    GraphRunner runner(device, g);
    runner.setResolution(4, 2);
    for (int f = 0; f < 4; ++f) runner.renderFrame();  // samples 0, NaN, 2, 3
    Image img = runner.readOutput("P.output");
    EXPECT_TRUE(std::isfinite(img.pixel(0, 0)[0]));
    // The NaN frame is dropped from the sum but still counts a frame (weights 1/n): 0 -> 0 -> 2/3 -> 2/3 + (3 - 2/3)/4.
    EXPECT_NEAR(img.pixel(0, 0)[0], 2.f / 3.f + (3.f - 2.f / 3.f) / 4.f, 1e-6f);
    EXPECT_EQ(static_cast<passes::Accumulate*>(g.passInstance("P"))->discardedSamples(), 8u);  // 4x2 pixels once
}

TEST_F(Passes, ToneMapperOperatorsMatchTheirFormulas) {
    auto srgb = [](float x) {
        x = std::clamp(x, 0.f, 1.f);
        return x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.f / 2.4f) - 0.055f;
    };
    const float v = 0.3f;  // source writes (v, 2v, 3v)
    struct Case {
        const char* op;
        float exposure;
        std::function<float(float)> curve;
    };
    const Case cases[] = {
        {"linear", 0.f, [](float x) { return std::clamp(x, 0.f, 1.f); }},
        {"reinhard", 1.f, [](float x) { return x / (1.f + x); }},
        {"aces", -1.f, [](float x) { return std::clamp((x * (2.51f * x + 0.03f)) / (x * (2.43f * x + 0.59f) + 0.14f), 0.f, 1.f); }},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.op);
        RenderGraph g = sourceInto("ToneMapper", props({{"base", v}, {"step", 0.0}}),
                                   props({{"operator", c.op}, {"exposure", c.exposure}}));
        g.markOutput("P.output");
        GraphRunner runner(device, g);
        runner.setResolution(4, 4);
        runner.renderFrame();
        Image img = runner.readOutput("P.output");
        for (int ch = 0; ch < 3; ++ch) {
            float expected = srgb(c.curve(v * float(ch + 1) * std::exp2(c.exposure)));
            EXPECT_NEAR(img.pixel(1, 2)[ch], expected, 0.5f / 255.f + 1e-4f) << "channel " << ch;
        }
        EXPECT_EQ(img.pixel(1, 2)[3], 1.f);
    }
}

TEST_F(Passes, ErrorMeasureGivesMapeAndRelMseAgainstAReferenceFile) {
    // Reference: constant (1, 2, 3); image: (1.1, 2.2, 3.3). MAPE per channel = 0.1 c / (c + 0.01).
    fs::path ref = test::tempDir("errormeasure") / "ref.exr";
    Image r(6, 5);
    for (uint32_t y = 0; y < 5; ++y)
        for (uint32_t x = 0; x < 6; ++x) {
            float* p = r.pixel(x, y);
            p[0] = 1.f, p[1] = 2.f, p[2] = 3.f, p[3] = 1.f;
        }
    writeExr(ref, r);
    RenderGraph g = sourceInto("ErrorMeasure", props({{"base", 1.1}, {"step", 0.0}}),
                               props({{"referenceFile", ref.string()}}));
    g.removeEdge("Src.output", "P.input");
    g.addEdge("Src.output", "P.input");
    g.markOutput("P.error");
    GraphRunner runner(device, g);
    runner.setResolution(6, 5);
    runner.renderFrame();
    runner.finish();
    auto m = static_cast<passes::ErrorMeasure*>(g.passInstance("P"))->lastMetrics();
    ASSERT_TRUE(m.valid);
    double mape = 0, rel = 0;
    for (double c : {1.0, 2.0, 3.0}) {
        double x = 1.1 * c;
        mape += std::abs(x - c) / (c + 0.01) / 3;
        rel += (x - c) * (x - c) / (c * c + 0.01) / 3;
    }
    EXPECT_NEAR(m.mape, mape, 1e-5);
    EXPECT_NEAR(m.relMse, rel, 1e-5);
    Image err = runner.readOutput("P.error");
    EXPECT_NEAR(err.pixel(5, 4)[1], 0.2 / 2.01, 1e-5);

    // A reference of the wrong size is an error naming both sizes.
    runner.setResolution(7, 5);
    try {
        runner.renderFrame();
        ADD_FAILURE();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("6x5"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("7x5"), std::string::npos) << e.what();
    }
}

TEST_F(Passes, ErrorMeasureMissingReferenceFileNamesIt) {
    RenderGraph g = sourceInto("ErrorMeasure", {}, props({{"referenceFile", "/nonexistent/ref.exr"}}));
    g.markOutput("P.error");
    GraphRunner runner(device, g);
    try {
        runner.compile();
        ADD_FAILURE();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/ref.exr"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("pass 'P'"), std::string::npos) << e.what();
    }
}
