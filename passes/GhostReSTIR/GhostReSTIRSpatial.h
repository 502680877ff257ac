// GhostReSTIR-Spatial: spatial reuse of Ghost ReSTIR (docs/algorithms.md section 4). Each pixel resamples from k
// random neighbours within a radius, shifted here by each sample's shift (restir/GhostShift.glsl; by default the
// hybrid shift: random replay of the prefix, the camera segment replayed or copied, then reconnection at x_k, the
// first rough pair; targets times the Jacobian), with pairwise MIS against its own (canonical) sample, by default
// defensive (`mis`); background pixels (no surface, no volume on the camera ray) keep their sample. The kernel
// (Spatial.comp) states the weights; one dispatch per neighbour and one for the canonical sample, so each dispatch
// traces at most two paths.
//
// Inputs:     reservoirs  buffer, the reservoirs to reuse (GhostReSTIR-Temporal or -Initial)
//             posW        rgba32f, the G-buffer's world positions (GBuffer.posW; w = -1 marks a background pixel,
//                         shaders/gbuffer.glsl: not reused and no neighbour)
// Outputs:    reused      buffer, the resampled reservoirs
// Properties: declared in GhostReSTIRSpatial.cpp; README "Pass reference" (ghost-render --list-passes --properties).
// Method baseline (Lin et al. 2021): BaselineSpatial.comp, neighbours + 1 taps including the pixel on an R2
// sequence, depth-and-light copy, Talbot MIS (the release uses 3 neighbours, radius 10).
// Metrics: neighbourShifts, failedShifts, replayCollisions, truncatedReplays and per reason cut*
//          (shaders/limits.glsl); the neighbours' samples shifted here by outcome (shift.success, .endedEarly,
//          .otherEvent, .ruleChanged, .blocked, .notScatter, .badJacobian, .noNeighbour) and the successful ones by
//          how far the target moved (shiftRatio.<replay|mapped>.<bin>: |log2 p_here |J| / p_there| below 1/16,
//          1/4, 1, 2, 4, or above), and the same for the canonical sample's inverse shifts (inverseShift.*);
//          shifts, shiftSegments, segmentsPerShift (what the shifts traced), laneOccupancy (GHOST_LANE_STATS
//          builds: the replays' SIMD lane occupancy); since the last compile.
#pragma once

#include "GhostReSTIRCommon.h"

namespace ghost::passes {

class GhostReSTIRSpatial : public restir::GhostPass {
public:
    GhostReSTIRSpatial(gpu::DevicePtr device, const Properties& props);
    std::string type() const override { return "GhostReSTIR-Spatial"; }
    graph::RenderPassReflection reflect(const graph::CompileData& data) const override;
    void execute(graph::RenderContext& ctx, const graph::RenderData& data) override;
    bool renderUI(Ui& ui) override;
    std::map<std::string, double> metrics() override;

private:
    bool mEnabled = true;
    uint32_t mNeighbours = 3;
    float mRadius = 4.f;
    uint32_t mRounds = 1;
    std::string mMis = "defensive";
    std::string mSuffix = "cached";
};

}  // namespace ghost::passes
