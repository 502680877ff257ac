// GhostReSTIR-Initial: the candidates of Ghost ReSTIR (docs/algorithms.md section 4). One null-scattering path per
// pixel from the shared sampler (shaders/path/NullScatteringPath.glsl: delta tracking, per-segment streams,
// NEE/phase MIS); every contribution event (NEE, emission at a tentative collision, a hit on an emitter, the
// environment) is a candidate in primary sample space with RIS weight luminance(F); weighted reservoir sampling
// keeps one. The reservoir (shaders/restir/GhostReservoir.glsl, 128 bytes) holds the path's stream key, the event,
// F, W and M = 1, the sampler settings every later replay of the sample uses, and the path's reconnection vertex
// for the hybrid shift (the first rough pair past x_1) and how its camera segment shifts (cameraShift), with this
// domain's side of the Jacobian (kernel ghost/Initial.comp, host side ghost/GhostInitial.*).
//
// Inputs:     none (needs a scene on the GPU)
// Outputs:    reservoirs  buffer, one GhostReservoir per pixel
// Properties: declared in PathSettings.cpp (maxBounces, mis: both methods), ghost/GhostInitial.cpp,
//             GhostReSTIRCommon.cpp (method) and baseline/BaselineInitial.cpp and BaselineStage.cpp; README "Pass
//             reference" (ghost-render --list-passes --properties).
// Method baseline (docs/baseline-notes.md section 3; baseline/BaselineInitial.*): its settings are unset by default
//   (the release's values). maxBounces is B, as for the Ghost method (unset: the scene's render.maxBounces; the
//   release ran 1, and 2 on its explosion), and sizes the reservoirs: a BaselineReservoir of 36 + 12 (B - 1)
//   bytes, so the Temporal, Spatial and Shade passes must have the same B (baseline/BaselineStage.h). mis is unused
//   (the Baseline samples lights only, NEE at every vertex).
// Random streams: salted kSaltReSTIRInitial (pathStreams.glsl), so a PathTracer in the same graph is independent.
// Metrics: paths, discardedCandidates (non-finite), majorantViolations, collisionsPerPath, truncatedPaths and
//          per reason cut* (shaders/limits.glsl), the kept samples by reconnection index (samplesK0, samplesK2,
//          samplesK3, samplesK4Plus) and by camera-segment shift (samplesCameraReplay, samplesCameraToVolume,
//          samplesCameraThrough), of the k = 0 ones those whose event comes before a second vertex
//          (samplesK0BeforeX2: no pair the rule could pick), the samples with a cached suffix past x_k
//          (samplesCachedSuffix), since the last compile. Baseline: pixels, candidates,
//          discardedCandidates, retargetLost (samples whose T~ target was 0), truncatedWalks and cut*, pyramidBytes,
//          pyramidHistoryBytes (last frame's density kept for temporal MIS; 0 for static scenes), pyramidBuilds.
#pragma once

#include "GhostReSTIRCommon.h"
#include "PathSettings.h"

namespace ghost::passes {

class GhostReSTIRInitial : public restir::GhostPass {
public:
    GhostReSTIRInitial(gpu::DevicePtr device, const Properties& props);
    std::string type() const override { return "GhostReSTIR-Initial"; }
    graph::RenderPassReflection reflect(const graph::CompileData& data) const override;
    void execute(graph::RenderContext& ctx, const graph::RenderData& data) override;

private:
    PathSettings mPath;  // maxBounces (B of either method), mis
};

}  // namespace ghost::passes
