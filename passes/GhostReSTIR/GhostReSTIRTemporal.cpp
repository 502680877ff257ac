#include "GhostReSTIRTemporal.h"

#include <algorithm>

#include "baseline/BaselineTemporal.h"
#include "ghost/GhostTemporal.h"
#include "scene/SceneGpu.h"

namespace ghost::passes {

using namespace restir;
using namespace restir::field;

GhostReSTIRTemporal::GhostReSTIRTemporal(gpu::DevicePtr device, const Properties& props)
    : GhostPass(std::move(device), "GhostReSTIR-Temporal",
                std::max(kReuseStatsCount, kBaselineReuseStatsCount)) {
    mProperties.add("enabled", mEnabled, "reuse last frame's reservoirs (off: this frame's pass through)");
    mProperties
        .add("maxHistory", mMaxHistory, "previous M capped at maxHistory x current M (the release's Baseline: 4)")
        .positive()
        .slider(1.f, 100.f, true);
    makeMethods<GhostTemporal, BaselineTemporal>(props);
}

graph::RenderPassReflection GhostReSTIRTemporal::reflect(const graph::CompileData&) const {
    graph::RenderPassReflection r;
    const uint32_t bytes = active().reservoirBytes();
    r.addInOut(kReservoirs, "this frame's reservoirs, combined with last frame's in place").buffer(bytes);
    r.addInput(kPrevReservoirs, "last frame's final reservoirs (history edge)").buffer(bytes);
    r.addInput(kMotion, "motion vectors: previous pixel minus this one").texture2D();
    active().reflect(r);
    r.addInternal(kState, "per pixel between the shift dispatches: the previous domain's targets").buffer(16);
    r.addOutput(kHistory,
                "a copy of the combined reservoirs, before any spatial reuse: the history edge's source when the "
                "graph feeds the next frame's temporal reuse from here instead of from the Spatial pass")
        .buffer(bytes);
    return r;
}

void GhostReSTIRTemporal::execute(graph::RenderContext& ctx, const graph::RenderData& data) {
    SceneGpu& scene = beginFrame(ctx);
    if (mEnabled) {  // else the reservoirs pass through untouched
        dispatchAll(ctx, data, scene, [&](gpu::ShaderVars& vars, uint32_t) {
            vars["Current"] = data.buffer(kReservoirs);
            vars["Previous"] = data.buffer(kPrevReservoirs);
            bindSampled(vars, "gMotion", data.texture(kMotion));
            vars["pc"]["frame"] = uint32_t(ctx.frame);
            vars["pc"]["seed"] = ctx.seed;
            vars["pc"]["historyValid"] = data.historyValid() ? 1u : 0u;
            vars["pc"]["maxHistory"] = mMaxHistory;
        });
        recordStats(ctx);
    }
    const gpu::BufferPtr& reservoirs = data.buffer(kReservoirs);
    ctx.cmd->copyBuffer(*reservoirs, *data.buffer(kHistory), reservoirs->size());
}

std::string GhostReSTIRTemporal::status() const {
    const auto& v = counters(false);
    return "previous samples " + std::to_string(v[0]) + ", failed shifts " + std::to_string(v[1]);
}

}  // namespace ghost::passes
