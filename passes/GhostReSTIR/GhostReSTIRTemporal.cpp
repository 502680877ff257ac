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
    mProperties
        .add("maxHistoryMoving", mMaxHistoryMoving,
             "the cap in frames whose temporal shift is not the identity (the camera moved, or the medium changed): "
             "a shift that fails there takes the history's share with it, so a long history costs more than it "
             "averages (README, Reuse ablation)")
        .positive()
        .slider(1.f, 100.f, true);
    makeMethods<GhostTemporal, BaselineTemporal>(props);
}

graph::RenderPassReflection GhostReSTIRTemporal::reflect(const graph::CompileData&) const {
    graph::RenderPassReflection r;
    const uint32_t bytes = active().reservoirBytes();
    r.addInOut(kReservoirs, "this frame's reservoirs, combined with last frame's in place").buffer(bytes);
    r.addInput(kPrevReservoirs, "last frame's final reservoirs (history edge)").buffer(bytes);
    r.addInput(kPrevReservoirsMoving,
               "optional: last frame's reservoirs read instead of prevReservoirs in frames whose shift is not the "
               "identity (the camera moved or the medium changed; a history edge, e.g. from Spatial.reused)")
        .buffer(bytes)
        .flags(graph::Field::Optional);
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
        // Under a still camera and medium the shift is the identity: the history carries over exactly, and the
        // longer it is the more it averages. Otherwise every frame's shift can fail or move the target.
        const bool moving = scene.frameMoved();
        const float cap = moving ? mMaxHistoryMoving : mMaxHistory;
        mMovingFrames += moving && data.historyValid() ? 1 : 0;
        dispatchAll(ctx, data, scene, [&](gpu::ShaderVars& vars, uint32_t) {
            vars["Current"] = data.buffer(kReservoirs);
            vars["Previous"] = data.buffer(moving && data.has(kPrevReservoirsMoving) ? kPrevReservoirsMoving
                                                                                     : kPrevReservoirs);
            if (vars.has("gMotion")) bindSampled(vars, "gMotion", data.texture(kMotion));  // not where nothing moved
            vars["pc"]["frame"] = uint32_t(ctx.frame);
            vars["pc"]["seed"] = ctx.seed;
            vars["pc"]["historyValid"] = data.historyValid() ? 1u : 0u;
            vars["pc"]["maxHistory"] = cap;
        });
        recordStats(ctx);
    }
    const gpu::BufferPtr& reservoirs = data.buffer(kReservoirs);
    ctx.cmd->copyBuffer(*reservoirs, *data.buffer(kHistory), reservoirs->size());
}

std::map<std::string, double> GhostReSTIRTemporal::metrics() {
    std::map<std::string, double> m = GhostPass::metrics();
    m["movingFrames"] = double(mMovingFrames);
    return m;
}

std::string GhostReSTIRTemporal::status() const {
    const auto& v = counters(false);
    return "previous samples " + std::to_string(v[0]) + ", failed shifts " + std::to_string(v[1]);
}

}  // namespace ghost::passes
