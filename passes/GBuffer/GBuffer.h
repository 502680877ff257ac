// GBuffer: primary visibility through the scene's BVH, for the passes that shade or reuse per pixel (ReSTIR's
// temporal reprojection needs the motion vectors). Misses (the ray escapes past every surface) have material
// 0xffffffff and in posW w = -1 when the pixel is background (the environment alone: no surface and no medium on
// the rays through its centre and corners) or -2 when not (property `background` says which test;
// shaders/gbuffer.glsl); volumes are not part of the G-buffer otherwise (they are sampled along the ray). An
// output smaller than the camera's resolution (the editor's render scale) is the same image: output pixel p is
// camera position (p + 0.5) x camera resolution / output size, as the path sampler's rays take it, and motion is
// in output pixels.
//
// Inputs:     none (needs a scene uploaded with SceneGpu::attach)
// Outputs:    posW         rgba32f   world position; w = distance along the primary ray, -1 on a background miss,
//                                    -2 on another miss
//             normW        rgba32f   shading normal (xyz), facing the camera
//             faceNormalW  rgba32f   geometric normal (xyz), facing the camera
//             viewW        rgba32f   unit direction from the point toward the camera (xyz; the ray's reverse)
//             materialId   r32ui     material index, 0xffffffff on a miss
//             motion       rg32f     previous pixel position minus this one, in pixels (misses: the direction
//                                    reprojected at infinity)
// Properties: declared in GBuffer.cpp; README "Pass reference" (ghost-render --list-passes --properties).
#pragma once

#include "graph/RenderPass.h"

namespace ghost::passes {

class GBuffer : public graph::RenderPass {
public:
    GBuffer(gpu::DevicePtr device, const Properties& props);
    std::string type() const override { return "GBuffer"; }
    graph::RenderPassReflection reflect(const graph::CompileData& data) const override;
    void execute(graph::RenderContext& ctx, const graph::RenderData& data) override;
    void setScene(Scene* scene) override { mScene = scene; }

private:
    bool mJitter = false;
    std::string mBackground = "density";
    Scene* mScene = nullptr;
    gpu::ComputePipelinePtr mKernel;
};

}  // namespace ghost::passes
