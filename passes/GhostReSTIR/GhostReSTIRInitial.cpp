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
    mProperties.read(props);
    mKernel = restir::createGhostKernel(mDevice, "Initial.comp");
}

graph::RenderPassReflection GhostReSTIRInitial::reflect(const graph::CompileData&) const {
    graph::RenderPassReflection r;
    r.addOutput(kReservoirs, "one GhostReservoir per pixel: this frame's candidate").buffer(restir::kReservoirBytes);
    return r;
}

uint32_t GhostReSTIRInitial::maxBounces() const { return mPath.maxBouncesFor(mScene); }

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
