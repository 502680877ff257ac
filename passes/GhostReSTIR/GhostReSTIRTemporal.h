// GhostReSTIR-Temporal: temporal reuse of Ghost ReSTIR (docs/algorithms.md section 4). Each pixel's reservoir is
// combined with last frame's reservoir of the pixel it reprojects to (the G-buffer's motion vectors), shifted here
// by the sample's shift (restir/GhostShift.glsl; by default the hybrid shift: random replay of the prefix, the
// camera segment replayed or copied, then reconnection at x_k, the first rough pair; `suffix` says when the path
// past x_k is traced again), with the generalized balance heuristic over {current, previous} and the previous
// confidence capped at maxHistory x the current one, or at maxHistoryMoving x in frames whose shift is not the
// identity (the camera moved or the medium changed: README "Reuse ablation"); where it is the identity, method
// ghost traces no shift at all (staticShift). Last frame's reservoirs come
// through a history edge: the Spatial pass's output, or this pass's own `history` output (a copy of
// what it combined, before spatial reuse; graphs/ghost_restir.json takes that: spatial reuse then improves the image
// without feeding the next frame, see README "Reuse ablation"). The previous domain
// (last frame's camera and volume) is evaluated where the MIS weights need it: by default with last frame's
// volume buffers (SceneGpu::bindPrevious; the scene keeps them one frame longer), which makes the weights exact;
// `previousVolume: current` evaluates it with this frame's volume instead, the paper's open option (docs/algorithms.md
// section 4): still a partition of unity, but a weight can credit the previous frame with paths it could not
// produce where the medium changed (kernel ghost/Temporal.comp, host side ghost/GhostTemporal.*), and it costs one
// more shift per pixel. Method ghost keeps the expected estimate of each combination in the output reservoirs
// (`estimate: expected`; under the identity shift a running mean of the colour over the whole history:
// ghost/TemporalCombine.glsl, docs/algorithms.md section 4), which Shade shows.
//
// InOut:      reservoirs      buffer, this frame's reservoirs (GhostReSTIR-Initial), combined in place
// Inputs:     prevReservoirs  buffer, last frame's reservoirs (a history edge)
//             prevReservoirsMoving  buffer, optional: read instead in frames whose shift is not the identity (a
//                             history edge; graphs/ghost_restir.json feeds it from Spatial.reused)
//             motion          rg32f, the G-buffer's motion vectors (GBuffer.motion)
//             posW            rgba32f, the G-buffer's world positions (GBuffer.posW; method ghost only): a background
//                             pixel (w = -1, shaders/gbuffer.glsl) keeps this frame's sample
// Outputs:    history         buffer, a copy of the combined reservoirs (a history edge's source)
// Properties: declared in GhostReSTIRTemporal.cpp (enabled, maxHistory, maxHistoryMoving), ghost/GhostTemporal.cpp and
//             baseline/BaselineStage.cpp; README "Pass reference" (ghost-render --list-passes --properties).
// Method baseline (Lin et al. 2021): baseline/BaselineTemporal.comp reprojects the sample's first vertex, copies
// depth and light sample, Talbot MIS with last frame's camera and density (baseline/BaselineTemporal.*).
// Metrics: temporalSamples (pixels with a previous sample), failedShifts, replayCollisions, truncatedReplays and
//          per reason cut* (shaders/limits.glsl), shift.* / shiftRatio.* / inverseShift.* as the Spatial pass's
//          (noNeighbour: the previous pixel off the image), since the last compile; changedVolumeFrames (frames whose medium
//          changed since the frame before, since the pass was made), previousVolumeBytes (last frame's volume buffers kept, last frame),
//          retracedSuffixFrames (frames whose shifts traced past x_k, since the pass was made), movingFrames
//          (frames with a history that used maxHistoryMoving, since the pass was made), identityFrames (frames
//          whose shift was taken as the identity, tracing nothing: staticShift identity under a still camera and
//          medium, since the pass was made); shifts,
//          shiftSegments, segmentsPerShift (what the shifts traced), laneOccupancy (GHOST_LANE_STATS builds: the
//          replays' SIMD lane occupancy), since the last compile.
#pragma once

#include "GhostReSTIRCommon.h"

namespace ghost::passes {

class GhostReSTIRTemporal : public restir::GhostPass {
public:
    GhostReSTIRTemporal(gpu::DevicePtr device, const Properties& props);
    std::string type() const override { return "GhostReSTIR-Temporal"; }
    graph::RenderPassReflection reflect(const graph::CompileData& data) const override;
    void execute(graph::RenderContext& ctx, const graph::RenderData& data) override;
    std::map<std::string, double> metrics() override;

private:
    std::string status() const override;

    bool mEnabled = true;
    float mMaxHistory = 40.f;  // 20 until 2026-12-24 (README, Reuse ablation)
    float mMaxHistoryMoving = 5.f;
    uint64_t mMovingFrames = 0;  // frames that used mMaxHistoryMoving, since the pass was made
};

}  // namespace ghost::passes
