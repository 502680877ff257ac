// SceneDebug: a quick, deterministic picture of a scene, to check that it loads and uploads as intended. Primary
// rays through the BVH shade surfaces by albedo under a headlight plus a sky term (emissive materials glow); each
// volume is ray marched at fixed steps inside its bounds (trilinear density and emission; the scattered part is a
// white light from above, self-shadowed by a 6-step march, plus 0.3 x the environment's mean radiance),
// composited over the environment map. Not physically based: a recognizable picture, cheaply.
//
// Inputs:     none (needs a scene uploaded with SceneGpu::attach: ghost-render --scene FILE)
// Outputs:    color    rgba32f, output resolution, linear radiance
// Properties: declared in SceneDebug.cpp; README "Pass reference" (ghost-render --list-passes --properties).
#pragma once

#include "graph/RenderPass.h"

namespace ghost::passes {

class SceneDebug : public graph::RenderPass {
public:
    SceneDebug(gpu::DevicePtr device, const Properties& props);
    std::string type() const override { return "SceneDebug"; }
    graph::RenderPassReflection reflect(const graph::CompileData& data) const override;
    void execute(graph::RenderContext& ctx, const graph::RenderData& data) override;
    void setScene(Scene* scene) override { mScene = scene; }

private:
    float mExposure = 1.f;
    uint32_t mSteps = 64;
    float mVolumeLight = 1.f;
    float mSurfaceLight = 1.f;
    Scene* mScene = nullptr;
    gpu::ComputePipelinePtr mKernel;
};

}  // namespace ghost::passes
