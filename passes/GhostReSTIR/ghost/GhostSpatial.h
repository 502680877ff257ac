// GhostSpatial: GhostReSTIR-Spatial's method ghost (kernel ghost/Spatial.comp; see GhostReSTIRSpatial.h): one
// dispatch per shift, 2k + 1 a round (each neighbour's sample shifted here, the canonical sample shifted there);
// its properties choose the MIS weights (mis), how much a neighbour's history counts here (neighbourConfidence) and
// whether the path past x_k is traced again (suffix).
#pragma once

#include "GhostStage.h"

namespace ghost::passes::restir {

struct SpatialSettings;

class GhostSpatial : public GhostStage {
public:
    GhostSpatial(GhostPass& node, PropertyList& list, const SpatialSettings& settings);
    uint32_t begin(SceneGpu& scene) override;
    gpu::ShaderVars vars(graph::RenderContext& ctx, const graph::RenderData& data, SceneGpu& scene,
                         uint32_t index) override;
    std::map<std::string, double> metrics() override;
    void load() override;

private:
    const SpatialSettings& mSettings;
    std::string mMis = "defensive";
    std::string mSuffix = "cached";
    float mNeighbourConfidence = 0.f;  // 0: a neighbour's M as it is
    std::string mEstimate = "expected";
    gpu::ComputePipelinePtr mFinalKernel;  // ghost/SpatialFinal.comp: the last dispatch
};

}  // namespace ghost::passes::restir
