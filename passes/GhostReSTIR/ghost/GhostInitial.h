// GhostInitial: GhostReSTIR-Initial's method ghost (kernel ghost/Initial.comp; see GhostReSTIRInitial.h): one path
// per pixel from the shared sampler with the node's PathSettings (or `paths` of them, one dispatch each), every event
// a candidate; its properties set the sample's shift (shift, cameraShift, nearField, maxAnisotropy, minRoughness)
// and its density lookups (lookup), stored with it.
#pragma once

#include "GhostStage.h"
#include "PathSettings.h"

namespace ghost::passes::restir {

// + the kept samples by reconnection index k (0, 2, 3, 4 or more), by camera-segment shift (replay, to a medium
// vertex, through), those with k = 0 before a second vertex, those with a cached suffix
constexpr uint32_t kInitialSampleStats = 5 + kCutReasons;
constexpr uint32_t kInitialStatsCount = kInitialSampleStats + 9;

class GhostInitial : public GhostStage {
public:
    GhostInitial(GhostPass& node, PropertyList& list, const PathSettings& path);
    void reflect(graph::RenderPassReflection& r) const override;
    // Resolves `lookup` against the scene, publishes it for the reuse passes and builds the kernel for it.
    void compile(const graph::CompileData& cd) override;
    uint32_t begin(SceneGpu&) override;  // one dispatch per candidate path
    gpu::ShaderVars vars(graph::RenderContext& ctx, const graph::RenderData& data, SceneGpu& scene,
                         uint32_t index) override;
    std::map<std::string, double> metrics() override;
    std::string status() const override;

private:
    uint32_t shiftMode() const;
    float nearField() const;  // world units
    bool resolveLookup() const;  // `lookup`, auto resolved against the scene's medium

    const PathSettings& mPath;  // maxBounces, mis: stored in every reservoir for its replays
    std::string mShift = "hybrid";
    std::string mCameraShift = "replay";
    std::optional<float> mNearField;
    float mMaxAbsG = 0.9f;
    float mMinRough = 0.3f;
    uint32_t mPaths = 1;
    std::string mLookup = "trilinear";
    std::string mEmission = "segment";  // emission events: one per segment, or (collision) per tentative collision
};

}  // namespace ghost::passes::restir
