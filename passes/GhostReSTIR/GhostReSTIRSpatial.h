// GhostReSTIR-Spatial: spatial reuse of Ghost ReSTIR (docs/algorithms.md section 4). Each pixel resamples from k
// random neighbours within a radius (by default partners in random matchings, so that each pair's two shifts are
// traced once for both pixels: `pairing`, ghost/SpatialReuse.glsl), shifted here by each sample's shift (restir/GhostShift.glsl; by default the
// hybrid shift: random replay of the prefix, the camera segment replayed or copied, then reconnection at x_k, the
// first rough pair; targets times the Jacobian), with pairwise MIS against its own (canonical) sample, by default
// defensive (`mis`); background pixels (no surface, no volume on the camera ray) keep their sample. The kernel
// (ghost/Spatial.comp) states the weights; one dispatch per shift a pixel traces (k with pairing shared, 2k with
// independent) and one for the canonical sample (host side ghost/GhostSpatial.*).
//
// Inputs:     reservoirs  buffer, the reservoirs to reuse (GhostReSTIR-Temporal or -Initial)
//             posW        rgba32f, the G-buffer's world positions (GBuffer.posW; w = -1 marks a background pixel,
//                         shaders/gbuffer.glsl: not reused and no neighbour)
// Outputs:    reused      buffer, the resampled reservoirs
//             estimate    rgba32f, the expected value over the last resampling's candidates of the estimate F * W
//                         of the one it chose (method ghost, estimate: expected; alpha 1), else alpha 0: the
//                         sum of every candidate's MIS-weighted contribution, the choice's conditional
//                         expectation, so the same luminance as F * W (the target is luminance) with less colour
//                         noise; Shade.estimate shows it
// Properties: declared in GhostReSTIRSpatial.cpp (enabled, neighbours, radius, rounds), ghost/GhostSpatial.cpp and
//             baseline/BaselineStage.cpp; README "Pass reference" (ghost-render --list-passes --properties).
// Method baseline (Lin et al. 2021): baseline/BaselineSpatial.comp, neighbours + 1 taps including the pixel on an
// R2 sequence, depth-and-light copy, Talbot MIS (the release uses 3 neighbours, radius 10).
// Metrics: neighbourShifts, failedShifts, pairingMismatches (pairing shared: records read from a pixel whose partner
//          the reader is not; 0 unless the matching is broken), replayCollisions, truncatedReplays and per reason cut*
//          (shaders/limits.glsl); the neighbours' samples shifted here by outcome (shift.success, .endedEarly,
//          .otherEvent, .ruleChanged, .blocked, .notScatter, .badJacobian, .noNeighbour) and the successful ones by
//          how far the target moved (shiftRatio.<replay|mapped>.<bin>: |log2 p_here |J| / p_there| below 1/16,
//          1/4, 1, 2, 4, or above), and the same for the canonical sample's inverse shifts (inverseShift.*);
//          shifts, shiftSegments, segmentsPerShift (what the shifts traced), laneOccupancy (GHOST_LANE_STATS
//          builds: the replays' SIMD lane occupancy); since the last compile.
#pragma once

#include "GhostReSTIRCommon.h"

namespace ghost::passes {

namespace restir {

// The properties both methods' spatial reuse has.
struct SpatialSettings {
    bool enabled = true;
    uint32_t neighbours = 3;
    float radius = 4.f;
    uint32_t rounds = 1;
    // This frame's neighbours: `neighbours`, unless the method chose otherwise in its begin() (method ghost's
    // stillNeighbours where nothing moved).
    uint32_t frameNeighbours = 3;
    // Consecutive frames, this one included, whose camera and medium did not change and which had a history (0:
    // this frame moved or starts the history; GhostReSTIRSpatial::execute).
    uint64_t stillRun = 0;
};
}  // namespace restir

class GhostReSTIRSpatial : public restir::GhostPass {
public:
    GhostReSTIRSpatial(gpu::DevicePtr device, const Properties& props);
    std::string type() const override { return "GhostReSTIR-Spatial"; }
    graph::RenderPassReflection reflect(const graph::CompileData& data) const override;
    void execute(graph::RenderContext& ctx, const graph::RenderData& data) override;

private:
    std::string status() const override;

    restir::SpatialSettings mSettings;
};

}  // namespace ghost::passes
