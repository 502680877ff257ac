#include "BaselineStage.h"

#include <algorithm>

#include "core/Error.h"
#include "scene/DensityPyramid.h"
#include "scene/Scene.h"
#include "scene/SceneGpu.h"

namespace ghost::passes::restir {

std::shared_ptr<DensityPyramid> updatedPyramid(const gpu::DevicePtr& device, const SceneGpu& scene,
                                               gpu::CommandList& cmd, uint64_t frame, uint32_t levels) {
    auto pyramid = DensityPyramid::shared(device, scene, levels);
    pyramid->update(cmd, frame);
    return pyramid;
}

uint32_t BaselineStage::reservoirBytes() const {
    return kBaselineReservoirBytes + kBaselineBounceBytes * (std::max(bounceCount(), 1u) - 1u);
}

void BaselineStage::compile(const graph::CompileData&) {
    const std::string file = "baseline/" + mFile;
    mKernel = mBuilt.get(file, sceneKernelDefines(mNode.scene()), [&](std::vector<gpu::ShaderDefine> d) {
        return createGhostKernel(mNode.device(), file, std::move(d));
    });
}

gpu::ShaderVars BaselineStage::kernelVars(graph::RenderContext& ctx, SceneGpu& scene, uint32_t levels) {
    const uint32_t b = bounceCount();
    if (b == 0)
        fail("pass '", mNode.name(), "' (", mNode.type(), "): property 'maxBounces': method baseline needs at least 1 "
             "(its sample's first vertex)", bounces().value ? "" : "; the scene's render.maxBounces is 0", ", got 0");
    GHOST_ASSERT(mKernel, "pass '", mNode.name(), "': the Baseline's kernel is built in compile()");
    mPyramid = updatedPyramid(mNode.device(), scene, *ctx.cmd, ctx.globalFrame, levels);
    gpu::ShaderVars vars(mKernel);
    scene.bind(vars);
    mPyramid->bind(vars);
    vars["Stats"] = mNode.statsBuffer();
    vars["pc"]["frame"] = uint32_t(ctx.frame);
    vars["pc"]["seed"] = ctx.seed;
    vars["pc"]["maxBounces"] = b;
    return vars;
}

PropertyList::Property& BaselineStage::option(PropertyList& list, const char* name, std::optional<uint32_t>& value,
                                              uint32_t fallback, const char* description) const {
    return list.add(name, value, description)
        .shownAs([&value, fallback] { return double(value.value_or(fallback)); })
        .visibleIf([this] { return shown(); });
}

PropertyList::Property& BaselineStage::option(PropertyList& list, const char* name, std::optional<float>& value,
                                              float fallback, const char* description) const {
    return list.add(name, value, description)
        .shownAs([&value, fallback] { return double(value.value_or(fallback)); })
        .visibleIf([this] { return shown(); });
}

void BaselineStage::declareTilde(PropertyList& list) {
    option(list, "tildeLevel", mTildeLevel, 1,
           "Baseline: T~ of reuse, density pyramid level (release mSpatialVisibilityMipLevel: 1)")
        .range(0, 7);
    option(list, "tildeStep", mTildeStep, 1.f,
           "Baseline: T~ of reuse, ray-marching step in voxels of that level (release: 1)")
        .range(0.05, 16.0)
        .slider(0.25, 4.0, true);
}

void BaselineStage::setTilde(gpu::ShaderVars& vars) const {
    vars["pc"]["tildeLevel"] = mTildeLevel.value_or(1);
    vars["pc"]["tildeStep"] = mTildeStep.value_or(1.f);
}

void BaselineReuseStage::declareReuse(PropertyList& list, bool tilde) {
    mBounces
        .declare(list, mNode.sceneSlot(), 1, 32,
                 "Baseline: scattering vertices per path (default: the scene's); sizes the reservoirs, so set the "
                 "same value on the Initial, Temporal, Spatial and Shade passes")
        .visibleIf([this] { return shown(); });
    mTilde = tilde;
    if (tilde) declareTilde(list);
}

gpu::ShaderVars BaselineReuseStage::vars(graph::RenderContext& ctx, const graph::RenderData&, SceneGpu& scene,
                                         uint32_t) {
    gpu::ShaderVars vars = kernelVars(ctx, scene);
    if (mTilde) setTilde(vars);
    return vars;
}

std::map<std::string, double> BaselineReuseStage::reuseMetrics(const char* shifted) const {
    const auto& v = mNode.counters(true);
    std::map<std::string, double> m = {
        {shifted, double(v[0])}, {"failedShifts", double(v[1])}, {"truncatedWalks", double(v[2])}};
    addCutMetrics(m, "Pixels", &v[3]);
    return m;
}

}  // namespace ghost::passes::restir
