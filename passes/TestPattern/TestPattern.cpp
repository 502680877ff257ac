#include "TestPattern.h"

namespace ghost::passes {

namespace {
const char* kOutput = "output";
const char* kCheckerSize = "checkerSize";
const char* kSpeed = "speed";
const char* kBrightness = "brightness";
}  // namespace

TestPattern::TestPattern(gpu::DevicePtr device, const Properties& props) : RenderPass(std::move(device)) {
    mCheckerSize = props.get<uint32_t>(kCheckerSize, mCheckerSize);
    mSpeed = props.get<float>(kSpeed, mSpeed);
    mBrightness = props.get<float>(kBrightness, mBrightness);
    if (mCheckerSize == 0) fail("property '", kCheckerSize, "': expected a positive integer, got 0");
    mKernel = createKernel("TestPattern.comp");
}

graph::RenderPassReflection TestPattern::reflect(const graph::CompileData&) const {
    graph::RenderPassReflection r;
    r.addOutput(kOutput, "the test image").texture2D().format(gpu::Format::RGBA32Float);
    return r;
}

void TestPattern::execute(graph::RenderContext& ctx, const graph::RenderData& data) {
    gpu::ShaderVars vars(mKernel);
    vars["gOutput"] = data.texture(kOutput);
    vars["pc"]["frame"] = uint32_t(ctx.frame);
    vars["pc"]["checkerSize"] = mCheckerSize;
    vars["pc"]["speed"] = mSpeed;
    vars["pc"]["brightness"] = mBrightness;
    dispatchOverOutput(ctx, data, vars);
}

bool TestPattern::renderUI(Ui& ui) {
    bool changed = false;
    int checker = int(mCheckerSize);
    if (ui.sliderInt(kCheckerSize, checker, 1, 64)) mCheckerSize = uint32_t(checker), changed = true;
    changed |= ui.sliderFloat(kSpeed, mSpeed, 0.f, 8.f);
    changed |= ui.sliderFloat(kBrightness, mBrightness, 0.f, 4.f);
    return changed;
}

Properties TestPattern::properties() const {
    Properties p;
    p.set(kCheckerSize, mCheckerSize);
    p.set(kSpeed, mSpeed);
    p.set(kBrightness, mBrightness);
    return p;
}

}  // namespace ghost::passes
