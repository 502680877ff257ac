#include "GhostReSTIRSpatial.h"

#include <algorithm>

#include "baseline/BaselineSpatial.h"
#include "ghost/GhostSpatial.h"
#include "scene/SceneGpu.h"

namespace ghost::passes {

using namespace restir;
using namespace restir::field;

GhostReSTIRSpatial::GhostReSTIRSpatial(gpu::DevicePtr device, const Properties& props)
    : GhostPass(std::move(device), "GhostReSTIR-Spatial",
                std::max(kReuseStatsCount, kBaselineReuseStatsCount)) {
    mProperties.add("enabled", mSettings.enabled, "resample from neighbouring pixels (off: the input is copied through)");
    mProperties.add("neighbours", mSettings.neighbours, "neighbours per pixel and round").range(1, 8);
    mProperties
        .add("radius", mSettings.radius,
             "neighbourhood radius in pixels (20 until 2026-12-21; README \"Reuse ablation\")")
        .range(1.f, 256.f)
        .slider(1.f, 64.f);
    mProperties.add("rounds", mSettings.rounds, "rounds of spatial reuse (the second reuses the first's output)")
        .range(1, 2);
    makeMethods<GhostSpatial, BaselineSpatial>(props, mSettings);
}

graph::RenderPassReflection GhostReSTIRSpatial::reflect(const graph::CompileData&) const {
    graph::RenderPassReflection r;
    const uint32_t bytes = active().reservoirBytes();
    r.addInput(kReservoirs, "the reservoirs to reuse").buffer(bytes);
    r.addInput(kPosW, "G-buffer world positions (w < 0: no surface)").texture2D();
    r.addOutput(kReused, "the resampled reservoirs").buffer(bytes);
    r.addInternal(kState, "per pixel: resampling weight sum, canonical MIS weight, M").buffer(16);
    r.addInternal(kFirstRound, "the first round's output when there are two").buffer(bytes);
    r.addOutput(kEstimate,
                "the pixel's estimate from the last resampling's candidates, its choice's expected value with the "
                "canonical's share as colourVariance sets it (alpha 1; method ghost with estimate: expected), "
                "or alpha 0 where the reservoir's own F * W stands (Shade.estimate)")
        .texture2D()
        .format(gpu::Format::RGBA32Float);
    r.addInternal(kEstimateSum, "per pixel between dispatches: the candidates' weighted contributions").buffer(16);
    active().reflect(r);
    return r;
}

void GhostReSTIRSpatial::execute(graph::RenderContext& ctx, const graph::RenderData& data) {
    SceneGpu& scene = beginFrame(ctx);
    // As GhostReSTIR-Temporal decides whether its shift is the identity (a frame without a history starts the run).
    const bool still = !scene.frameMoved();
    mSettings.stillRun = still ? (data.historyValid() ? mSettings.stillRun + 1 : 1) : 0;
    const gpu::BufferPtr& input = data.buffer(kReservoirs);
    const gpu::BufferPtr& output = data.buffer(kReused);
    // Alpha 0: the Shade pass shades the reservoir's own F * W (method ghost's kernel writes alpha 1 over it where
    // it computed the expected value).
    ctx.cmd->clearTexture(*data.texture(kEstimate), {0.f, 0.f, 0.f, 0.f});
    if (!mSettings.enabled) {
        ctx.cmd->copyBuffer(*input, *output, input->size());
        return;
    }
    for (uint32_t round = 0; round < mSettings.rounds; ++round) {
        mSettings.frameNeighbours = mSettings.neighbours;  // the method's begin() may change it for this frame
        const gpu::BufferPtr& in = round == 0 ? input : data.buffer(kFirstRound);
        const gpu::BufferPtr& out = round + 1 == mSettings.rounds ? output : data.buffer(kFirstRound);
        // One shift per dispatch: 2k (pairing shared: each shift, then its combination) or 2k + 1 of
        // ghost/Spatial.comp and its combining kernel, k + 1 of baseline/BaselineSpatial.comp.
        dispatchAll(ctx, data, scene, [&](gpu::ShaderVars& vars, uint32_t phase) {
            vars["Input"] = in;
            vars["Output"] = out;
            vars["State"] = data.buffer(kState);
            if (vars.has("gEstimate")) {  // method ghost
                vars["EstimateSum"] = data.buffer(kEstimateSum);
                vars["gEstimate"] = data.texture(kEstimate);
                vars["pc"]["lastRound"] = round + 1 == mSettings.rounds ? 1u : 0u;
            }
            bindSampled(vars, "gPosW", data.texture(kPosW));
            vars["pc"]["frame"] = uint32_t(ctx.frame);
            vars["pc"]["seed"] = ctx.seed;
            vars["pc"]["neighbours"] = mSettings.frameNeighbours;
            vars["pc"]["radius"] = mSettings.radius;
            vars["pc"]["round"] = round;
            vars["pc"]["phase"] = active().phase(phase);
        });
    }
    recordStats(ctx);
}

std::string GhostReSTIRSpatial::status() const {
    const auto& v = counters(false);
    return "neighbour shifts " + std::to_string(v[0]) + ", failed " + std::to_string(v[1]);
}

}  // namespace ghost::passes
