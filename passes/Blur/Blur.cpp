#include "Blur.h"

namespace ghost::passes {

namespace {
const char* kInput = "input";
const char* kOutput = "output";
const char* kRadius = "radius";
const char* kSigma = "sigma";
}  // namespace

Blur::Blur(gpu::DevicePtr device, const Properties& props) : RenderPass(std::move(device)) {
    mRadius = props.get<uint32_t>(kRadius, mRadius);
    mSigma = props.get<float>(kSigma, mSigma);
    if (mRadius > 32) fail("property '", kRadius, "': expected at most 32, got ", mRadius);
    if (!(mSigma > 0.f)) fail("property '", kSigma, "': expected a positive number, got ", mSigma);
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

bool Blur::renderUI(Ui& ui) {
    bool changed = false;
    int radius = int(mRadius);
    if (ui.sliderInt(kRadius, radius, 0, 32)) mRadius = uint32_t(radius), changed = true;
    changed |= ui.sliderFloat(kSigma, mSigma, 0.1f, 16.f);
    return changed;
}

Properties Blur::properties() const {
    Properties p;
    p.set(kRadius, mRadius);
    p.set(kSigma, mSigma);
    return p;
}

}  // namespace ghost::passes
