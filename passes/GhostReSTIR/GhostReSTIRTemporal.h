// GhostReSTIR-Temporal: temporal reuse of Ghost ReSTIR (docs/algorithms.md section 4). Each pixel's reservoir is
// combined with last frame's reservoir of the pixel it reprojects to (the G-buffer's motion vectors), shifted here
// by the sample's shift (restir/GhostShift.glsl: replay, camera-segment copy, reconnection), with the generalized balance heuristic
// over {current, previous} and the previous confidence capped at maxHistory x the current one. Last frame's
// reservoirs come through a history edge: the Spatial pass's output, or this pass's own `history` output (a copy of
// what it combined, before spatial reuse; graphs/ghost_restir.json takes that: spatial reuse then improves the image
// without feeding the next frame, see README "Reuse ablation"). The previous domain
// (last frame's camera and volume) is evaluated where the MIS weights need it: by default with last frame's
// volume buffers (SceneGpu::bindPrevious; the scene keeps them one frame longer), which makes the weights exact;
// `previousVolume: current` evaluates it with this frame's volume instead, the paper's open option (docs/algorithms.md
// section 4): still a partition of unity, but a weight can credit the previous frame with paths it could not
// produce where the medium changed (kernel Temporal.comp), and it costs one more shift per pixel.
//
// InOut:      reservoirs      buffer, this frame's reservoirs (GhostReSTIR-Initial), combined in place
// Inputs:     prevReservoirs  buffer, last frame's reservoirs (a history edge)
//             motion          rg32f, the G-buffer's motion vectors (GBuffer.motion)
// Outputs:    history         buffer, a copy of the combined reservoirs (a history edge's source)
// Properties: enabled    (bool, true)    off: this frame's reservoirs pass through
//             maxHistory (float, 20)     previous M capped at maxHistory x current M (the release's Baseline: 4)
//             previousVolume (string, "exact")  exact | current: the volume the previous domain is evaluated
//                        with when the medium changed since last frame (see above; static media: no difference)
//             suffix     (string, "auto")  auto | cached | retrace: past the reconnection vertex a shift
//                        multiplies by the sample's cached suffix (restir/GhostReservoir.glsl), or traces the path
//                        again; auto retraces in frames where the medium changed since the last (the cached suffix
//                        is then the other frame's medium: biased), caches otherwise
//             method     (string, "ghost")  ghost | baseline (Lin et al. 2021: BaselineTemporal.comp reprojects
//                        the sample's first vertex, copies depth and light sample, Talbot MIS with last frame's
//                        camera and density); tildeLevel, tildeStep: its T~ (BaselineSettings.h)
// Metrics: temporalSamples (pixels with a previous sample), failedShifts, replayCollisions, truncatedReplays and
//          per reason cut* (shaders/limits.glsl), shift.* / shiftRatio.* / inverseShift.* as the Spatial pass's
//          (noNeighbour: the previous pixel off the image), since the last compile; changedVolumeFrames (frames whose medium
//          changed since the frame before, since the pass was made), previousVolumeBytes (last frame's volume buffers kept, last frame),
//          retracedSuffixFrames (frames whose shifts traced past x_k, since the pass was made); shifts,
//          shiftSegments, segmentsPerShift (what the shifts traced, since the last compile).
#pragma once

#include "GhostReSTIRCommon.h"

namespace ghost::passes {

class GhostReSTIRTemporal : public restir::GhostPass {
public:
    GhostReSTIRTemporal(gpu::DevicePtr device, const Properties& props);
    std::string type() const override { return "GhostReSTIR-Temporal"; }
    graph::RenderPassReflection reflect(const graph::CompileData& data) const override;
    void execute(graph::RenderContext& ctx, const graph::RenderData& data) override;
    void combine(graph::RenderContext& ctx, const graph::RenderData& data);
    void executeBaseline(graph::RenderContext& ctx, const graph::RenderData& data);
    bool renderUI(Ui& ui) override;
    std::map<std::string, double> metrics() override;

private:
    bool mEnabled = true;
    float mMaxHistory = 20.f;
    std::string mPreviousVolume = "exact";
    std::string mSuffix = "auto";
    uint64_t mChangedVolumeFrames = 0, mPreviousVolumeBytes = 0, mRetracedSuffixFrames = 0;
};

}  // namespace ghost::passes
