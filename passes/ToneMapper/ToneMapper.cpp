#include "ToneMapper.h"

#include <cmath>

namespace ghost::passes {

namespace {
const char* kInput = "input";
const char* kOutput = "output";
const char* kExposure = "exposure";
const char* kOperator = "operator";
const char* kSrgb = "srgb";
const std::vector<std::string> kOperators = {"linear", "reinhard", "aces"};
}  // namespace

ToneMapper::ToneMapper(gpu::DevicePtr device, const Properties& props) : RenderPass(std::move(device)) {
    mProperties.add(kExposure, mExposure, "stops: the input is scaled by 2^exposure").slider(-10.0, 10.0);
    mProperties.add(kOperator, mOperator, kOperators,
                    "the tone curve: linear (clamp), reinhard (x / (1 + x)), aces (Narkowicz's fit)");
    mProperties.add(kSrgb, mSrgb, "apply the sRGB transfer function");
    mProperties.read(props);
    mKernel = createKernel("ToneMapper.comp");
}

graph::RenderPassReflection ToneMapper::reflect(const graph::CompileData&) const {
    graph::RenderPassReflection r;
    r.addInput(kInput, "linear radiance").texture2D();
    r.addOutput(kOutput, "display image (sRGB-encoded, 8 bits)").texture2D().format(gpu::Format::RGBA8Unorm);
    return r;
}

void ToneMapper::execute(graph::RenderContext& ctx, const graph::RenderData& data) {
    gpu::ShaderVars vars(mKernel);
    bindSampled(vars, "gInput", data.texture(kInput));
    vars["gOutput"] = data.texture(kOutput);
    vars["pc"]["scale"] = std::exp2(mExposure);
    vars["pc"]["op"] = uint32_t(std::find(kOperators.begin(), kOperators.end(), mOperator) - kOperators.begin());
    vars["pc"]["srgb"] = mSrgb ? 1u : 0u;
    dispatchOverOutput(ctx, data, vars);
}

}  // namespace ghost::passes
