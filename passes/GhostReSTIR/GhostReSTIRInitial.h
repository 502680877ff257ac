// GhostReSTIR-Initial: the candidates of Ghost ReSTIR (docs/algorithms.md section 4). One null-scattering path per
// pixel from the shared sampler (shaders/path/NullScatteringPath.glsl: delta tracking, per-segment streams,
// NEE/phase MIS); every contribution event (NEE, emission at a tentative collision, a hit on an emitter, the
// environment) is a candidate in primary sample space with RIS weight luminance(F); weighted reservoir sampling
// keeps one. The reservoir (shaders/restir/GhostReservoir.glsl, 128 bytes) holds the path's stream key, the event,
// F, W and M = 1, the sampler settings every later replay of the sample uses, and the path's reconnection vertex
// for the hybrid shift (the first rough pair past x_1) and how its camera segment shifts (cameraShift), with this
// domain's side of the Jacobian.
//
// Inputs:     none (needs a scene on the GPU)
// Outputs:    reservoirs  buffer, one GhostReservoir per pixel
// Properties: maxBounces (uint, the scene's render.maxBounces, else 8)  scattering vertices per path
//             mis        (string, "mis")  nee | phase | mis: which strategies reach emitters (as the PathTracer)
//             method     (string, "ghost")  ghost | baseline (Lin et al. 2021: BaselineInitial.comp, see below)
//             shift      (string, "hybrid")  hybrid | replay | reconnection (restir/GhostShift.glsl); stored with
//                        each sample with the rule below, so every reuse pass shifts it the same way
//             cameraShift (string, "replay")  replay | copy: a shift replays delta tracking from the offset's camera
//                        ray, or (copy) keeps the camera segment's end: x_1 at the base's distance along the offset's
//                        camera ray through forced nulls, or no real collision on it (restir/GhostReservoir.glsl)
//             nearField  (float, unset: 1% of the scene bounds' diagonal)  reconnect only across longer segments
//             maxAnisotropy (float, 0.9)  medium vertices with |g| at most this are rough
//             minRoughness  (float, 0.3)  glossy surfaces from this roughness on are rough (diffuse always)
// Method baseline (docs/baseline-notes.md section 3; the release's defaults; written only when set):
//             candidates    (uint, 4)      distance samples per pixel, up to 4 per traversal (release mInitialM)
//             starLevel     (uint, 1)      T* and distance sampling: conservative pyramid level, nearest
//             neeLevel      (uint, 2)      candidates' shadow rays: T~ pyramid level (release lighting mip)
//             neeStep       (float, 1.5)   and step in voxels of that level (release scale 2 at mip 2)
//             tildeLevel, tildeStep (1, 1) T~ of the retargeting after RIS (BaselineSettings.h)
//             pyramidLevels (uint, 4)      levels of the density pyramid (release scripts: 4 to 7)
//             indirectLevel (uint, starLevel + 1 within the pyramid)  T* and distance sampling after a bounce
//                                          (the release's useCoarserGridForIndirectBounce, on by default)
//             rouletteFrom  (uint, 3)      Russian roulette in the medium from this vertex on (release: 3; 0 off)
//   maxBounces is B, as for the Ghost method (unset: the scene's render.maxBounces; the release ran 1, and 2 on
//   its explosion), and sizes the reservoirs: a BaselineReservoir of 36 + 12 (B - 1) bytes, so the Temporal,
//   Spatial and Shade passes must have the same B (BaselineSettings.h). mis is unused (the Baseline samples
//   lights only, NEE at every vertex).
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
    bool renderUI(Ui& ui) override;
    std::map<std::string, double> metrics() override;
    uint32_t maxBounces() const;
    uint32_t shiftMode() const;
    float nearField() const;  // world units

private:
    void executeBaseline(graph::RenderContext& ctx, const graph::RenderData& data);

    PathSettings mPath;  // maxBounces, mis: stored in every reservoir for its replays
    std::string mShift = "hybrid";
    std::string mCameraShift = "replay";
    std::optional<float> mNearField;
    float mMaxAbsG = 0.9f;
    float mMinRough = 0.3f;
    std::optional<uint32_t> mCandidates, mStarLevel, mNeeLevel, mPyramidLevels, mIndirectLevel, mRouletteFrom;
    uint32_t indirectLevel() const;  // method baseline: mIndirectLevel, else starLevel + 1 within the pyramid
    std::optional<float> mNeeStep;
};

}  // namespace ghost::passes
