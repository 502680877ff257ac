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
//
// The density background test is most of the pass's time on a volume scene (five rays per missing pixel walked
// through the density). Its answer depends only on the camera's rays, the output size, the scene's triangles and
// its volumes, so with `backgroundCache` on the pass keeps it per pixel in a buffer of its own and, in a frame
// where none of those changed since the frame it was computed in (its own record: the camera's ray parameters,
// the size, SceneGpu::id and volumeGeneration), reads it instead of tracing (metric `backgroundReusedFrames`).
// The outputs are then bit-identical to tracing it again.
//
// Where not even the motion vectors changed (the record, and last frame's camera as the motion vectors reproject
// with it: a still camera from the second frame of a run on), every output is what the pass wrote the last time it
// ran, so with `keepStill` on (the outputs are then persistent: no other pass's resources share their memory) it
// dispatches nothing (metric `keptFrames`, counted in backgroundReusedFrames too). On lavapipe a kernel costs about
// its whole code per pixel whatever branch a pixel takes (README, What a kernel costs on lavapipe), so the cached
// test alone still cost 1.7-3.7 ms a frame at 96x54.
#pragma once

#include <array>
#include <atomic>
#include <map>

#include "graph/RenderPass.h"

namespace ghost::passes {

class GBuffer : public graph::RenderPass {
public:
    GBuffer(gpu::DevicePtr device, const Properties& props);
    std::string type() const override { return "GBuffer"; }
    graph::RenderPassReflection reflect(const graph::CompileData& data) const override;
    // A new plan's outputs hold nothing; the kernel is built for the scene's kind (sceneKernelDefines).
    void compile(const graph::CompileData&) override;
    void execute(graph::RenderContext& ctx, const graph::RenderData& data) override;
    void setScene(Scene* scene) override { mScene = scene; }
    std::map<std::string, double> metrics() override;

private:
    bool keepsStill() const { return mKeepStill && !mJitter; }  // keepStill applies (jitter moves every frame's rays)
    // What the cached background answers were computed for: the camera's ray parameters (position, axes, field of
    // view, aspect, resolution: shaders/camera.glsl cameraRay), the output size, the GPU scene and its volume
    // generation.
    struct BackgroundRecord {
        std::array<float, 16> camera{};
        uint32_t width = 0, height = 0;
        uint64_t scene = 0, volumes = 0;
        bool operator==(const BackgroundRecord&) const = default;
    };

    bool mJitter = false;
    std::string mBackground = "density";
    bool mBackgroundCache = true;
    bool mKeepStill = true;
    Scene* mScene = nullptr;
    gpu::ComputePipelinePtr mKernel;
    // One uint per output pixel (16 bytes while not caching): 1 where a miss is not background.
    gpu::BufferPtr mBackgroundFlags;
    BackgroundRecord mRecord;
    bool mRecordValid = false;
    // What the outputs were last written for (keepStill): the background record and last frame's view-projection.
    BackgroundRecord mKeptRecord;
    std::array<float, 16> mKeptPrevViewProj{};
    bool mKeptValid = false;
    std::atomic<uint64_t> mFrames{0}, mReusedFrames{0}, mKeptFrames{0};  // metrics() may be read from another thread
};

}  // namespace ghost::passes
