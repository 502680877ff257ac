// TestPattern: a procedural image for checking graphs, outputs and timing without a scene: colour ramps, a
// checkerboard and a disc that moves with the frame index.
//
// Outputs:    output   rgba32f, output resolution
// Properties: declared in TestPattern.cpp; README "Pass reference" (ghost-render --list-passes --properties).
#pragma once

#include "graph/RenderPass.h"

namespace ghost::passes {

class TestPattern : public graph::RenderPass {
public:
    TestPattern(gpu::DevicePtr device, const Properties& props);
    std::string type() const override { return "TestPattern"; }
    graph::RenderPassReflection reflect(const graph::CompileData& data) const override;
    void execute(graph::RenderContext& ctx, const graph::RenderData& data) override;

private:
    uint32_t mCheckerSize = 8;
    float mSpeed = 1.f;
    float mBrightness = 1.f;
    gpu::ComputePipelinePtr mKernel;
};

}  // namespace ghost::passes
