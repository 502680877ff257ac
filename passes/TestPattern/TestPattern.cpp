#include "TestPattern.h"

namespace ghost::passes {

namespace {
const char* kOutput = "output";
const char* kCheckerSize = "checkerSize";
const char* kSpeed = "speed";
const char* kBrightness = "brightness";
}  // namespace

TestPattern::TestPattern(gpu::DevicePtr device, const Properties& props) : RenderPass(std::move(device)) {
    mProperties.add(kCheckerSize, mCheckerSize, "checker cell size in pixels").positive().slider(1, 64);
    mProperties.add(kSpeed, mSpeed, "disc speed in pixels per frame").slider(0.0, 8.0);
    mProperties.add(kBrightness, mBrightness, "scale of the whole image").slider(0.0, 4.0);
    mProperties.read(props);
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

}  // namespace ghost::passes
