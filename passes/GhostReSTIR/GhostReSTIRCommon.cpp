#include "GhostReSTIRCommon.h"

#include <filesystem>

#include "core/Error.h"
#include "scene/Scene.h"
#include "scene/SceneGpu.h"

namespace ghost::passes::restir {

gpu::ComputePipelinePtr createGhostKernel(const gpu::DevicePtr& device, const std::string& file,
                                          std::vector<gpu::ShaderDefine> defines) {
    namespace fs = std::filesystem;
    std::string label = "GhostReSTIR/" + file;
    for (const auto& d : defines) label += " " + d.name;
    return gpu::ComputePipeline::create(
        device, {fs::path(GHOST_SOURCE_DIR) / "passes/GhostReSTIR" / file, std::move(defines), {}, true}, label);
}

ReplaySettings publishedReplaySettings(const graph::CompileData& cd) {
    ReplaySettings r;
    if (!cd.published) return r;
    const auto is = [&](const char* key, const char* value) {
        const auto it = cd.published->find(key);
        return it != cd.published->end() && it->second == value;
    };
    r.stochasticLookup = is(kPublishedLookup, "stochastic");
    r.cameraCopy = is(kPublishedCameraShift, "copy");
    r.collisionEmission = is(kPublishedEmission, "collision");
    return r;
}

SceneGpu& requireGhostScene(Scene* scene, const std::string& pass, const std::string& type) {
    SceneGpu& gpu = requireSceneGpu(scene, pass, type);
    if (scene->volumes().size() > 1)
        fail("pass '", pass, "' (", type, "): scene '", scene->desc().sourceFile.string(), "' has ",
             scene->volumes().size(), " volumes; the path sampler tracks one medium (volume 0) so far");
    return gpu;
}

bool GhostPass::renderUI(Ui& ui) {
    const bool changed = RenderPass::renderUI(ui);
    if (changed) choose();
    ui.text(status());
    return changed;
}

void GhostPass::declareMethod() {
    mProperties.add("method", mMethod, {"ghost", "baseline"},
                    "ReSTIR method (ghost: this paper; baseline: Lin et al. 2021)");
}

SceneGpu& GhostPass::beginFrame(graph::RenderContext& ctx, bool* restarted) {
    SceneGpu& gpu = requireGhostScene(mScene, name(), type());
    if (restarted) *restarted = mResetStats;
    if (mResetStats) {
        ctx.cmd->fillBuffer(*mStats.buffer(), 0);
        mResetStats = false;
    }
    return gpu;
}

}  // namespace ghost::passes::restir
