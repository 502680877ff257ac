#include "GBuffer.h"

#include "scene/SceneGpu.h"

namespace ghost::passes {

namespace {
const char* kPosW = "posW";
const char* kNormalW = "normW";
const char* kFaceNormalW = "faceNormalW";
const char* kViewW = "viewW";
const char* kMaterialId = "materialId";
const char* kMotion = "motion";
const char* kJitter = "jitter";
const char* kBackground = "background";
}  // namespace

GBuffer::GBuffer(gpu::DevicePtr device, const Properties& props) : RenderPass(std::move(device)) {
    mProperties.add(kJitter, mJitter, "offset primary rays by the camera's sub-pixel jitter (Halton 2,3)");
    mProperties.add(kBackground, mBackground, {"density", "bounds"},
                    "which misses are background (posW.w = -1; other misses -2): density: the rays through the "
                    "pixel's centre and corners meet no surface and no non-zero density, so every path there sees "
                    "the environment alone and Ghost ReSTIR's reuse leaves the pixel as it is; bounds: the centre's "
                    "ray misses every volume's bounds (empty space inside a volume's box is then reused like the "
                    "medium)");
    mProperties.read(props);
    mKernel = createKernel("GBuffer.comp");
}

graph::RenderPassReflection GBuffer::reflect(const graph::CompileData&) const {
    graph::RenderPassReflection r;
    r.addOutput(kPosW, "world position, w = hit distance (-1: background miss, -2: another miss)").texture2D().format(gpu::Format::RGBA32Float);
    r.addOutput(kNormalW, "shading normal").texture2D().format(gpu::Format::RGBA32Float);
    r.addOutput(kFaceNormalW, "geometric normal").texture2D().format(gpu::Format::RGBA32Float);
    r.addOutput(kViewW, "direction toward the camera").texture2D().format(gpu::Format::RGBA32Float);
    r.addOutput(kMaterialId, "material index, 0xffffffff on a miss").texture2D().format(gpu::Format::R32Uint);
    r.addOutput(kMotion, "previous minus current pixel position").texture2D().format(gpu::Format::RG32Float);
    return r;
}

void GBuffer::execute(graph::RenderContext& ctx, const graph::RenderData& data) {
    SceneGpu& sceneGpu = requireSceneGpu(mScene, name(), type());
    gpu::ShaderVars vars(mKernel);
    sceneGpu.bind(vars);
    vars["gPosW"] = data.texture(kPosW);
    vars["gNormalW"] = data.texture(kNormalW);
    vars["gFaceNormalW"] = data.texture(kFaceNormalW);
    vars["gViewW"] = data.texture(kViewW);
    vars["gMaterialId"] = data.texture(kMaterialId);
    vars["gMotion"] = data.texture(kMotion);
    vars["pc"]["jitter"] = mJitter ? 1u : 0u;
    vars["pc"]["densityBackground"] = mBackground == "density" ? 1u : 0u;
    dispatchOverOutput(ctx, data, vars);
}

}  // namespace ghost::passes
