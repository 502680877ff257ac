#include "GhostReSTIRSpatial.h"

#include "scene/Scene.h"
#include "scene/SceneGpu.h"

namespace ghost::passes {

namespace {
const char* kReservoirs = "reservoirs";
const char* kPosW = "posW";
const char* kReused = "reused";
const char* kState = "state";
const char* kFirstRound = "firstRound";
}  // namespace

GhostReSTIRSpatial::GhostReSTIRSpatial(gpu::DevicePtr device, const Properties& props)
    : GhostPass(std::move(device), "GhostReSTIR-Spatial", restir::kReuseStatsCount) {
    mProperties.add("enabled", mEnabled, "resample from neighbouring pixels (off: the input is copied through)");
    mProperties.add("neighbours", mNeighbours, "neighbours per pixel and round").range(1, 8);
    mProperties
        .add("radius", mRadius, "neighbourhood radius in pixels (20 until 2026-12-21; README \"Reuse ablation\")")
        .range(1.f, 256.f)
        .slider(1.f, 64.f);
    mProperties.add("rounds", mRounds, "rounds of spatial reuse (the second reuses the first's output)").range(1, 2);
    mProperties.add("mis", mMis, {"pairwise", "defensive"},
                    "method ghost: MIS weights, pairwise (each pair splits its share by the balance heuristic), or defensive (the "
                    "pixel's own sample keeps its confidence share whatever the neighbours' targets; "
                    "shaders/restir/ResamplingMis.glsl)");
    mProperties.add("suffix", mSuffix, {"cached", "retrace"},
                    "method ghost: past the reconnection vertex a shift multiplies by the sample's cached suffix "
                    "(cached: one frame's scene, exact) or traces the path again (retrace: for comparison)");
    mBaseline.declare(mProperties, true, &mScene);
    mProperties.read(props);
    mKernel = restir::createGhostKernel(mDevice, "Spatial.comp");
}

graph::RenderPassReflection GhostReSTIRSpatial::reflect(const graph::CompileData&) const {
    graph::RenderPassReflection r;
    const uint32_t bytes = mBaseline.reservoirBytes();
    r.addInput(kReservoirs, "the reservoirs to reuse").buffer(bytes);
    r.addInput(kPosW, "G-buffer world positions (w < 0: no surface)").texture2D();
    r.addOutput(kReused, "the resampled reservoirs").buffer(bytes);
    r.addInternal(kState, "per pixel: resampling weight sum, canonical MIS weight, M").buffer(16);
    r.addInternal(kFirstRound, "the first round's output when there are two").buffer(bytes);
    return r;
}

void GhostReSTIRSpatial::execute(graph::RenderContext& ctx, const graph::RenderData& data) {
    SceneGpu& sceneGpu = beginFrame(ctx);
    const gpu::BufferPtr& input = data.buffer(kReservoirs);
    const gpu::BufferPtr& output = data.buffer(kReused);
    if (!mEnabled) {
        ctx.cmd->copyBuffer(*input, *output, input->size());
        return;
    }
    for (uint32_t round = 0; round < mRounds; ++round) {
        const gpu::BufferPtr& in = round == 0 ? input : data.buffer(kFirstRound);
        const gpu::BufferPtr& out = round + 1 == mRounds ? output : data.buffer(kFirstRound);
        // Spatial.comp: one shift per dispatch (2k + 1 dispatches); BaselineSpatial.comp: one per neighbour.
        const uint32_t lastPhase = mBaseline.baseline() ? mNeighbours : 2 * mNeighbours;
        for (uint32_t phase = 0; phase <= lastPhase; ++phase) {
            gpu::ShaderVars vars =
                mBaseline.baseline() ? baselineVars(ctx, sceneGpu, "BaselineSpatial.comp") : gpu::ShaderVars(mKernel);
            if (mBaseline.baseline()) {
                vars["pc"]["tildeLevel"] = mBaseline.level();
                vars["pc"]["tildeStep"] = mBaseline.step();
            } else {
                sceneGpu.bind(vars);
            }
            vars["Input"] = in;
            vars["Output"] = out;
            vars["State"] = data.buffer(kState);
            bindSampled(vars, "gPosW", data.texture(kPosW));
            vars["Stats"] = mStats.buffer();
            vars["pc"]["frame"] = uint32_t(ctx.frame);
            vars["pc"]["seed"] = ctx.seed;
            vars["pc"]["neighbours"] = mNeighbours;
            vars["pc"]["radius"] = mRadius;
            vars["pc"]["round"] = round;
            vars["pc"]["phase"] = phase;
            if (!mBaseline.baseline()) {
                vars["pc"]["defensive"] = mMis == "defensive" ? 1u : 0u;
                vars["pc"]["retraceSuffix"] = mSuffix == "retrace" ? 1u : 0u;
            }
            dispatchOverOutput(ctx, data, vars);
        }
    }
    mStats.record(*ctx.cmd, ctx.globalFrame);
}

std::map<std::string, double> GhostReSTIRSpatial::metrics() {
    const auto& v = counters(true);
    if (mBaseline.baseline()) {
        std::map<std::string, double> m = {
            {"neighbourShifts", double(v[0])}, {"failedShifts", double(v[1])}, {"truncatedWalks", double(v[2])}};
        addCutMetrics(m, "Pixels", &v[3]);
        return m;
    }
    std::map<std::string, double> m = {{"neighbourShifts", double(v[0])},
                                       {"failedShifts", double(v[1])},
                                       {"replayCollisions", restir::counter64(&v[2])}};
    addCutMetrics(m, "Replays", &v[4]);
    m["reconnectionShifts"] = double(v[4 + kCutReasons]);
    m["failedReconnectionShifts"] = double(v[5 + kCutReasons]);
    restir::addReuseShiftMetrics(m, v);
    return m;
}

bool GhostReSTIRSpatial::renderUI(Ui& ui) {
    const bool changed = RenderPass::renderUI(ui);
    const auto& v = counters(false);
    ui.text("neighbour shifts " + std::to_string(v[0]) + ", failed " + std::to_string(v[1]));
    return changed;
}

}  // namespace ghost::passes
