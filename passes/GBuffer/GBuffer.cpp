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
}  // namespace

GBuffer::GBuffer(gpu::DevicePtr device, const Properties& props) : RenderPass(std::move(device)) {
    mProperties.add(kJitter, mJitter, "offset primary rays by the camera's sub-pixel jitter (Halton 2,3)");
    mProperties.read(props);
    mKernel = createKernel("GBuffer.comp");
}

graph::RenderPassReflection GBuffer::reflect(const graph::CompileData&) const {
    graph::RenderPassReflection r;
    r.addOutput(kPosW, "world position, w = hit distance (-1: miss)").texture2D().format(gpu::Format::RGBA32Float);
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
    dispatchOverOutput(ctx, data, vars);
}

}  // namespace ghost::passes
