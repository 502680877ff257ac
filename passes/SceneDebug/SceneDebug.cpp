#include "SceneDebug.h"

#include "scene/SceneGpu.h"

namespace ghost::passes {

namespace {
const char* kColor = "color";
const char* kExposure = "exposure";
const char* kSteps = "steps";
const char* kVolumeLight = "volumeLight";
const char* kSurfaceLight = "surfaceLight";
}  // namespace

SceneDebug::SceneDebug(gpu::DevicePtr device, const Properties& props) : RenderPass(std::move(device)) {
    mProperties.add(kExposure, mExposure, "multiplies the output").min(0).slider(0.0, 16.0);
    mProperties.add(kSteps, mSteps, "ray-march steps per volume").range(1, 1024);
    mProperties.add(kVolumeLight, mVolumeLight, "radiance of the white light from above that volumes scatter")
        .min(0)
        .slider(0.0, 4.0);
    mProperties.add(kSurfaceLight, mSurfaceLight, "strength of the headlight and sky term on surfaces")
        .min(0)
        .slider(0.0, 4.0);
    mProperties.read(props);
    mKernel = createKernel("SceneDebug.comp");
}

graph::RenderPassReflection SceneDebug::reflect(const graph::CompileData&) const {
    graph::RenderPassReflection r;
    r.addOutput(kColor, "the scene: surfaces, ray-marched volumes, environment").texture2D().format(gpu::Format::RGBA32Float);
    return r;
}

void SceneDebug::execute(graph::RenderContext& ctx, const graph::RenderData& data) {
    SceneGpu& sceneGpu = requireSceneGpu(mScene, name(), type());
    gpu::ShaderVars vars(mKernel);
    sceneGpu.bind(vars);
    vars["gOutput"] = data.texture(kColor);
    vars["pc"]["exposure"] = mExposure;
    vars["pc"]["steps"] = mSteps;
    vars["pc"]["volumeLight"] = mVolumeLight;
    vars["pc"]["surfaceLight"] = mSurfaceLight;
    dispatchOverOutput(ctx, data, vars);
}

}  // namespace ghost::passes
