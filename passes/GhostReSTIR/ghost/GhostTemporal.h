// GhostTemporal: GhostReSTIR-Temporal's method ghost (kernel ghost/Temporal.comp; see GhostReSTIRTemporal.h): one
// dispatch per shift, the previous domain evaluated with last frame's volume buffers or this frame's
// (previousVolume), the path past x_k cached or traced again (suffix); under a still camera and medium no shift
// is traced at all (staticShift: identity).
#pragma once

#include "GhostStage.h"

namespace ghost::passes::restir {

class GhostTemporal : public GhostStage {
public:
    GhostTemporal(GhostPass& node, PropertyList& list);
    // posW, after the node's motion: a background pixel keeps this frame's sample.
    void reflect(graph::RenderPassReflection& r) const override;
    // Did the medium change since last frame? Then three dispatches with previousVolume current, else two; one when
    // neither the camera nor the medium changed (staticShift: identity).
    uint32_t begin(SceneGpu& scene) override;
    gpu::ShaderVars vars(graph::RenderContext& ctx, const graph::RenderData& data, SceneGpu& scene,
                         uint32_t index) override;
    std::map<std::string, double> metrics() override;
    void load() override;

private:
    std::string mPreviousVolume = "exact";
    std::string mSuffix = "auto";
    std::string mStaticShift = "identity";
    std::string mEstimate = "expected";
    std::string mMis = "balance";
    bool mMoving = false;  // this frame's camera moved or medium changed
    gpu::ComputePipelinePtr mIdentityKernel;  // ghost/TemporalIdentity.comp: the identity frames' combination
    bool mReevaluate = false, mRetrace = false, mIdentity = false;  // this frame's
    uint64_t mChangedVolumeFrames = 0, mPreviousVolumeBytes = 0, mRetracedSuffixFrames = 0, mIdentityFrames = 0;
};

}  // namespace ghost::passes::restir
