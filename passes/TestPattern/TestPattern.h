// TestPattern: a procedural image for checking graphs, outputs and timing without a scene: colour ramps, a
// checkerboard and a disc that moves with the frame index.
//
// Outputs:    output   rgba32f, output resolution
// Properties: checkerSize (uint, 8)  checker cell size in pixels
//             speed       (float, 1) disc speed in pixels per frame
//             brightness  (float, 1) scale of the whole image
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
