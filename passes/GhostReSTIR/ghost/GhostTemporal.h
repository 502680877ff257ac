// GhostTemporal: GhostReSTIR-Temporal's method ghost (kernel ghost/Temporal.comp; see GhostReSTIRTemporal.h): one
// dispatch per shift, the previous domain evaluated with last frame's volume buffers or this frame's
// (previousVolume), the path past x_k cached or traced again (suffix).
#pragma once

#include "GhostStage.h"

namespace ghost::passes::restir {

class GhostTemporal : public GhostStage {
public:
    GhostTemporal(GhostPass& node, PropertyList& list);
    // posW, after the node's motion: a background pixel keeps this frame's sample.
    void reflect(graph::RenderPassReflection& r) const override;
    // Did the medium change since last frame? Then three dispatches with previousVolume current, else two.
    uint32_t begin(SceneGpu& scene) override;
    gpu::ShaderVars vars(graph::RenderContext& ctx, const graph::RenderData& data, SceneGpu& scene,
                         uint32_t index) override;
    std::map<std::string, double> metrics() override;

private:
    std::string mPreviousVolume = "exact";
    std::string mSuffix = "auto";
    bool mReevaluate = false, mRetrace = false;  // this frame's
    uint64_t mChangedVolumeFrames = 0, mPreviousVolumeBytes = 0, mRetracedSuffixFrames = 0;
};

}  // namespace ghost::passes::restir
