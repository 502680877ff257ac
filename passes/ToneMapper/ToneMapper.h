// ToneMapper: linear radiance -> a display image: exposure, a tone curve, the sRGB transfer function, 8 bits.
//
// Inputs:     input    float 2D texture (linear radiance)
// Outputs:    output   rgba8, display-referred (sRGB-encoded values), what PNGs and the window show
// Properties: declared in ToneMapper.cpp; README "Pass reference" (ghost-render --list-passes --properties).
#pragma once

#include "graph/RenderPass.h"

namespace ghost::passes {

class ToneMapper : public graph::RenderPass {
public:
    ToneMapper(gpu::DevicePtr device, const Properties& props);
    std::string type() const override { return "ToneMapper"; }
    graph::RenderPassReflection reflect(const graph::CompileData& data) const override;
    void execute(graph::RenderContext& ctx, const graph::RenderData& data) override;

private:
    float mExposure = 0.f;
    std::string mOperator = "aces";
    bool mSrgb = true;
    gpu::ComputePipelinePtr mKernel;
};

}  // namespace ghost::passes
