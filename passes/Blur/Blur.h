// Blur: a Gaussian blur of a 2D texture (one pass over a (2r+1)^2 window), for testing graphs with a
// dependency; also a handy debug view.
//
// Inputs:     input    any float 2D texture
// Outputs:    output   rgba32f, output resolution
// Properties: declared in Blur.cpp; README "Pass reference" (ghost-render --list-passes --properties).
#pragma once

#include "graph/RenderPass.h"

namespace ghost::passes {

class Blur : public graph::RenderPass {
public:
    Blur(gpu::DevicePtr device, const Properties& props);
    std::string type() const override { return "Blur"; }
    graph::RenderPassReflection reflect(const graph::CompileData& data) const override;
    void execute(graph::RenderContext& ctx, const graph::RenderData& data) override;

private:
    uint32_t mRadius = 2;
    float mSigma = 1.5f;
    gpu::ComputePipelinePtr mKernel;
};

}  // namespace ghost::passes
