#include "GhostReSTIRCommon.h"

#include <filesystem>

#include "core/Error.h"
#include "scene/DensityPyramid.h"
#include "scene/Scene.h"
#include "scene/SceneGpu.h"

namespace ghost::passes::restir {

gpu::ComputePipelinePtr createGhostKernel(const gpu::DevicePtr& device, const std::string& file) {
    namespace fs = std::filesystem;
    return gpu::ComputePipeline::create(
        device, {fs::path(GHOST_SOURCE_DIR) / "passes/GhostReSTIR" / file, {}, {}, true}, "GhostReSTIR/" + file);
}

void addShiftMetrics(std::map<std::string, double>& m, const std::string& prefix, const uint32_t* words) {
    static const char* outcomes[kShiftOutcomes] = {"success",      "endedEarly", "otherEvent", "ruleChanged",
                                                   "blocked",      "notScatter", "badJacobian", "noNeighbour"};
    static const char* bins[kShiftRatioBins] = {"lt0.0625", "lt0.25", "lt1", "lt2", "lt4", "ge4"};
    for (uint32_t i = 0; i < kShiftOutcomes; ++i) m[prefix + "." + outcomes[i]] = double(words[i]);
    for (uint32_t kind = 0; kind < 2; ++kind)
        for (uint32_t b = 0; b < kShiftRatioBins; ++b)
            m[prefix + "Ratio." + (kind ? "mapped." : "replay.") + bins[b]] =
                double(words[kShiftOutcomes + kind * kShiftRatioBins + b]);
}

void addShiftCostMetrics(std::map<std::string, double>& m, const uint32_t* words) {
    const double shifts = double(words[0]), segments = counter64(&words[1]);
    m["shifts"] = shifts;
    m["shiftSegments"] = segments;
    m["segmentsPerShift"] = shifts > 0 ? segments / shifts : 0.0;
    const double laneWork = counter64(&words[3]), groupWork = counter64(&words[5]);
    if (groupWork > 0) m["laneOccupancy"] = laneWork / groupWork;
}

void addReuseShiftMetrics(std::map<std::string, double>& m, const std::vector<uint32_t>& counters) {
    addShiftMetrics(m, "shift", &counters[kReuseForwardShifts]);
    addShiftMetrics(m, "inverseShift", &counters[kReuseForwardShifts + kShiftStatsWords]);
    addShiftCostMetrics(m, &counters[kReuseCost]);
}

SceneGpu& requireGhostScene(Scene* scene, const std::string& pass, const std::string& type) {
    SceneGpu& gpu = requireSceneGpu(scene, pass, type);
    if (scene->volumes().size() > 1)
        fail("pass '", pass, "' (", type, "): scene '", scene->desc().sourceFile.string(), "' has ",
             scene->volumes().size(), " volumes; the path sampler tracks one medium (volume 0) so far");
    return gpu;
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

gpu::ShaderVars GhostPass::baselineVars(graph::RenderContext& ctx, SceneGpu& scene, const char* file, uint32_t levels) {
    mBaseline.check(name(), type());
    if (!mBaselineKernel) mBaselineKernel = createGhostKernel(mDevice, file);
    mPyramid = updatedPyramid(mDevice, scene, *ctx.cmd, ctx.globalFrame, levels);
    gpu::ShaderVars vars(mBaselineKernel);
    scene.bind(vars);
    mPyramid->bind(vars);
    vars["Stats"] = mStats.buffer();
    vars["pc"]["frame"] = uint32_t(ctx.frame);
    vars["pc"]["seed"] = ctx.seed;
    vars["pc"]["maxBounces"] = mBaseline.bounces();
    return vars;
}

}  // namespace ghost::passes::restir
