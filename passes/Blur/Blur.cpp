#include "Blur.h"

namespace ghost::passes {

namespace {
const char* kInput = "input";
const char* kOutput = "output";
const char* kRadius = "radius";
const char* kSigma = "sigma";
}  // namespace

Blur::Blur(gpu::DevicePtr device, const Properties& props) : RenderPass(std::move(device)) {
    mProperties.add(kRadius, mRadius, "half window size in pixels (0 copies the input)").max(32).slider(0, 32);
    mProperties.add(kSigma, mSigma, "Gaussian standard deviation in pixels").positive().slider(0.1, 16.0);
    mProperties.read(props);
    mKernel = createKernel("Blur.comp");
}

graph::RenderPassReflection Blur::reflect(const graph::CompileData&) const {
    graph::RenderPassReflection r;
    r.addInput(kInput, "the image to blur").texture2D();
    r.addOutput(kOutput, "the blurred image").texture2D().format(gpu::Format::RGBA32Float);
    return r;
}

void Blur::execute(graph::RenderContext& ctx, const graph::RenderData& data) {
    gpu::ShaderVars vars(mKernel);
    bindSampled(vars, "gInput", data.texture(kInput));
    vars["gOutput"] = data.texture(kOutput);
    vars["pc"]["radius"] = mRadius;
    vars["pc"]["sigma"] = mSigma;
    dispatchOverOutput(ctx, data, vars);
}

}  // namespace ghost::passes
