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
    mExposure = props.get<float>(kExposure, mExposure);
    mSteps = props.get<uint32_t>(kSteps, mSteps);
    mVolumeLight = props.get<float>(kVolumeLight, mVolumeLight);
    mSurfaceLight = props.get<float>(kSurfaceLight, mSurfaceLight);
    if (mSteps < 1 || mSteps > 1024) fail("property '", kSteps, "': expected 1 to 1024, got ", mSteps);
    if (!(mExposure >= 0.f)) fail("property '", kExposure, "': expected a non-negative number, got ", mExposure);
    if (!(mVolumeLight >= 0.f)) fail("property '", kVolumeLight, "': expected a non-negative number, got ", mVolumeLight);
    if (!(mSurfaceLight >= 0.f)) fail("property '", kSurfaceLight, "': expected a non-negative number, got ", mSurfaceLight);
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

bool SceneDebug::renderUI(Ui& ui) {
    bool changed = ui.sliderFloat(kExposure, mExposure, 0.f, 16.f);
    int steps = int(mSteps);
    if (ui.sliderInt(kSteps, steps, 1, 1024)) mSteps = uint32_t(steps), changed = true;
    changed |= ui.sliderFloat(kVolumeLight, mVolumeLight, 0.f, 4.f);
    changed |= ui.sliderFloat(kSurfaceLight, mSurfaceLight, 0.f, 4.f);
    return changed;
}

Properties SceneDebug::properties() const {
    Properties p;
    p.set(kExposure, mExposure);
    p.set(kSteps, mSteps);
    p.set(kVolumeLight, mVolumeLight);
    p.set(kSurfaceLight, mSurfaceLight);
    return p;
}

}  // namespace ghost::passes
