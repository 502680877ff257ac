#include "GhostReSTIRInitial.h"

#include "scene/Scene.h"
#include "scene/SceneGpu.h"

namespace ghost::passes {

namespace {
const char* kReservoirs = "reservoirs";
constexpr uint32_t kStatsCount = 5 + kCutReasons;
}  // namespace

GhostReSTIRInitial::GhostReSTIRInitial(gpu::DevicePtr device, const Properties& props)
    : GhostPass(std::move(device), "GhostReSTIR-Initial", kStatsCount) {
    mPath.declare(mProperties, &mScene);
    mProperties.add("method", mMethod, {"ghost"}, "ReSTIR method (ghost: this paper)");
    mProperties.add("shift", mShift, {"hybrid", "replay", "reconnection"},
                    "shift mapping of the samples: replay the prefix and reconnect at the first rough pair past x_1"
                    " (hybrid), replay whole paths (replay), or reconnect at x_2 whatever the roughness"
                    " (reconnection)");
    mProperties.add("nearField", mNearField,
                    "reconnect only across more than this distance (world units; unset: 1% of the scene's diagonal)")
        .range(0.0f, 1e6f);
    mProperties.add("maxAnisotropy", mMaxAbsG, "a medium vertex is rough when |g| is at most this").range(0.0f, 1.0f);
    mProperties.add("minRoughness", mMinRough, "a glossy surface vertex is rough from this roughness on (diffuse: always)")
        .range(0.0f, 1.0f);
    mProperties.read(props);
    mKernel = restir::createGhostKernel(mDevice, "Initial.comp");
}

graph::RenderPassReflection GhostReSTIRInitial::reflect(const graph::CompileData&) const {
    graph::RenderPassReflection r;
    r.addOutput(kReservoirs, "one GhostReservoir per pixel: this frame's candidate").buffer(restir::kReservoirBytes);
    return r;
}

uint32_t GhostReSTIRInitial::maxBounces() const { return mPath.maxBouncesFor(mScene); }

uint32_t GhostReSTIRInitial::shiftMode() const {
    // shaders/restir/GhostReservoir.glsl kShiftHybrid, kShiftReplay, kShiftReconnection
    return mShift == "replay" ? 1u : mShift == "reconnection" ? 2u : 0u;
}

float GhostReSTIRInitial::nearField() const {
    if (mNearField) return *mNearField;
    if (!mScene) return 0.0f;
    const Bounds3f b = mScene->bounds();
    return b.empty() ? 0.0f : 0.01f * length(b.diagonal());
}

void GhostReSTIRInitial::execute(graph::RenderContext& ctx, const graph::RenderData& data) {
    SceneGpu& sceneGpu = beginFrame(ctx);
    gpu::ShaderVars vars(mKernel);
    sceneGpu.bind(vars);
    vars["Reservoirs"] = data.buffer(kReservoirs);
    vars["Stats"] = mStats.buffer();
    vars["pc"]["frame"] = uint32_t(ctx.frame);
    vars["pc"]["seed"] = ctx.seed;
    vars["pc"]["maxBounces"] = maxBounces();
    vars["pc"]["misMode"] = mPath.misMode();
    vars["pc"]["shift"] = shiftMode();
    vars["pc"]["nearField"] = nearField();
    vars["pc"]["maxAbsG"] = mMaxAbsG;
    vars["pc"]["minRough"] = mMinRough;
    dispatchOverOutput(ctx, data, vars);
    mStats.record(*ctx.cmd, ctx.globalFrame);
}

std::map<std::string, double> GhostReSTIRInitial::metrics() {
    const auto& v = counters(true);
    const double paths = v[0];
    std::map<std::string, double> m = {{"paths", paths},
                                       {"discardedCandidates", double(v[1])},
                                       {"majorantViolations", double(v[2])},
                                       {"collisionsPerPath", paths > 0 ? restir::counter64(&v[3]) / paths : 0.0}};
    addCutMetrics(m, "Paths", &v[5]);
    return m;
}

bool GhostReSTIRInitial::renderUI(Ui& ui) {
    const bool changed = RenderPass::renderUI(ui);
    const auto& v = counters(false);
    ui.text("paths " + std::to_string(v[0]) + ", discarded candidates " + std::to_string(v[1]));
    return changed;
}

}  // namespace ghost::passes
