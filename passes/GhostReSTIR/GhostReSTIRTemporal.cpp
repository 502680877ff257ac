#include "GhostReSTIRTemporal.h"

#include "scene/Scene.h"
#include "scene/SceneGpu.h"

namespace ghost::passes {

namespace {
const char* kReservoirs = "reservoirs";
const char* kPrevReservoirs = "prevReservoirs";
const char* kMotion = "motion";
const char* kPosW = "posW";
const char* kState = "state";
const char* kHistory = "history";
}  // namespace

GhostReSTIRTemporal::GhostReSTIRTemporal(gpu::DevicePtr device, const Properties& props)
    : GhostPass(std::move(device), "GhostReSTIR-Temporal", restir::kReuseStatsCount) {
    mProperties.add("enabled", mEnabled, "reuse last frame's reservoirs (off: this frame's pass through)");
    mProperties
        .add("maxHistory", mMaxHistory, "previous M capped at maxHistory x current M (the release's Baseline: 4)")
        .positive()
        .slider(1.f, 100.f, true);
    mProperties.add("previousVolume", mPreviousVolume, {"exact", "current"},
                    "the volume the previous frame's domain is evaluated with when the medium changed: last frame's "
                    "(exact) or this frame's (the paper's open option); static media: no difference");
    mProperties.add("suffix", mSuffix, {"auto", "cached", "retrace"},
                    "method ghost: past the reconnection vertex a shift multiplies by the sample's cached suffix "
                    "(cached), traces the path again (retrace), or caches unless the medium changed since last frame "
                    "(auto: exact under animation; shaders/restir/GhostReservoir.glsl)");
    mBaseline.declare(mProperties, true, &mScene);
    mProperties.read(props);
    mKernel = restir::createGhostKernel(mDevice, "Temporal.comp");
}

graph::RenderPassReflection GhostReSTIRTemporal::reflect(const graph::CompileData&) const {
    graph::RenderPassReflection r;
    const uint32_t bytes = mBaseline.reservoirBytes();
    r.addInOut(kReservoirs, "this frame's reservoirs, combined with last frame's in place").buffer(bytes);
    r.addInput(kPrevReservoirs, "last frame's final reservoirs (history edge)").buffer(bytes);
    r.addInput(kMotion, "motion vectors: previous pixel minus this one").texture2D();
    if (!mBaseline.baseline())
        r.addInput(kPosW, "G-buffer world positions (w = -1: background, kept as it is)").texture2D();
    r.addInternal(kState, "per pixel between the shift dispatches: the previous domain's targets").buffer(16);
    r.addOutput(kHistory,
                "a copy of the combined reservoirs, before any spatial reuse: the history edge's source when the "
                "graph feeds the next frame's temporal reuse from here instead of from the Spatial pass")
        .buffer(bytes);
    return r;
}

void GhostReSTIRTemporal::execute(graph::RenderContext& ctx, const graph::RenderData& data) {
    combine(ctx, data);
    const gpu::BufferPtr& reservoirs = data.buffer(kReservoirs);
    ctx.cmd->copyBuffer(*reservoirs, *data.buffer(kHistory), reservoirs->size());
}

void GhostReSTIRTemporal::combine(graph::RenderContext& ctx, const graph::RenderData& data) {
    if (mBaseline.baseline()) return executeBaseline(ctx, data);
    SceneGpu& sceneGpu = beginFrame(ctx);
    if (!mEnabled) return;  // the reservoirs pass through untouched
    // Did the medium change since last frame (a sequence moved on)? Then the previous domain is evaluated with last
    // frame's volume buffers (exact), or re-evaluated with this frame's (previousVolume: current).
    const bool changed = sceneGpu.volumesChanged();
    const bool reevaluate = changed && mPreviousVolume == "current";
    mChangedVolumeFrames += changed ? 1 : 0;
    const bool retrace = mSuffix == "retrace" || (mSuffix == "auto" && changed);
    mRetracedSuffixFrames += retrace ? 1 : 0;
    mPreviousVolumeBytes = sceneGpu.previousVolumeBytes();
    // One dispatch per shift (Temporal.comp): the current sample to the previous pixel, the previous sample at its
    // own pixel (only when re-evaluating), then the previous sample here and the combination.
    for (uint32_t phase = 0; phase < 3; ++phase) {
        if (phase == 1 && !reevaluate) continue;
        gpu::ShaderVars vars(mKernel);
        if (phase < 2 && !reevaluate) sceneGpu.bindPrevious(vars);  // the previous domain as it was
        else sceneGpu.bind(vars);
        vars["Current"] = data.buffer(kReservoirs);
        vars["Previous"] = data.buffer(kPrevReservoirs);
        vars["State"] = data.buffer(kState);
        bindSampled(vars, "gMotion", data.texture(kMotion));
        bindSampled(vars, "gPosW", data.texture(kPosW));
        vars["Stats"] = mStats.buffer();
        vars["pc"]["frame"] = uint32_t(ctx.frame);
        vars["pc"]["seed"] = ctx.seed;
        vars["pc"]["historyValid"] = (mEnabled && data.historyValid()) ? 1u : 0u;
        vars["pc"]["reevaluatePrevious"] = reevaluate ? 1u : 0u;
        vars["pc"]["maxHistory"] = mMaxHistory;
        vars["pc"]["phase"] = phase;
        vars["pc"]["retraceSuffix"] = retrace ? 1u : 0u;
        dispatchOverOutput(ctx, data, vars);
    }
    mStats.record(*ctx.cmd, ctx.globalFrame);
}

void GhostReSTIRTemporal::executeBaseline(graph::RenderContext& ctx, const graph::RenderData& data) {
    SceneGpu& sceneGpu = beginFrame(ctx);
    if (!mEnabled) return;
    gpu::ShaderVars vars = baselineVars(ctx, sceneGpu, "BaselineTemporal.comp");
    vars["Current"] = data.buffer(kReservoirs);
    vars["Previous"] = data.buffer(kPrevReservoirs);
    bindSampled(vars, "gMotion", data.texture(kMotion));
    vars["pc"]["historyValid"] = data.historyValid() ? 1u : 0u;
    vars["pc"]["maxHistory"] = mMaxHistory;
    vars["pc"]["tildeLevel"] = mBaseline.level();
    vars["pc"]["tildeStep"] = mBaseline.step();
    dispatchOverOutput(ctx, data, vars);
    mStats.record(*ctx.cmd, ctx.globalFrame);
}

std::map<std::string, double> GhostReSTIRTemporal::metrics() {
    const auto& v = counters(true);
    if (mBaseline.baseline()) {
        std::map<std::string, double> m = {
            {"temporalSamples", double(v[0])}, {"failedShifts", double(v[1])}, {"truncatedWalks", double(v[2])}};
        addCutMetrics(m, "Pixels", &v[3]);
        return m;
    }
    std::map<std::string, double> m = {{"temporalSamples", double(v[0])},
                                       {"failedShifts", double(v[1])},
                                       {"replayCollisions", restir::counter64(&v[2])}};
    addCutMetrics(m, "Replays", &v[4]);
    m["reconnectionShifts"] = double(v[4 + kCutReasons]);
    m["failedReconnectionShifts"] = double(v[5 + kCutReasons]);
    restir::addReuseShiftMetrics(m, v);
    m["changedVolumeFrames"] = double(mChangedVolumeFrames);
    m["retracedSuffixFrames"] = double(mRetracedSuffixFrames);
    m["previousVolumeBytes"] = double(mPreviousVolumeBytes);
    return m;
}

bool GhostReSTIRTemporal::renderUI(Ui& ui) {
    const bool changed = RenderPass::renderUI(ui);
    const auto& v = counters(false);
    ui.text("previous samples " + std::to_string(v[0]) + ", failed shifts " + std::to_string(v[1]));
    return changed;
}

}  // namespace ghost::passes
