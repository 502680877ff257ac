// GhostSpatial: GhostReSTIR-Spatial's method ghost (kernels ghost/Spatial.comp, which traces the shifts, and
// ghost/SpatialFinal.comp, which combines them; see GhostReSTIRSpatial.h): with pairing shared (each pixel's sample
// shifted to its partner, which serves both) each neighbour's shift and then its combination, 2k dispatches a
// round, the last combination with the canonical and the final weight; with independent (each neighbour's sample
// shifted here, the canonical sample shifted there, combined in the shifting kernel) 2k shifts and the final one; its properties choose who traces the shifts (pairing), the MIS weights (mis), how much a neighbour's history counts here (neighbourConfidence) and
// whether the path past x_k is traced again (suffix), and how many neighbours a frame where nothing moved takes
// (stillNeighbours).
#pragma once

#include <optional>

#include "GhostStage.h"

namespace ghost::passes::restir {

struct SpatialSettings;

class GhostSpatial : public GhostStage {
public:
    GhostSpatial(GhostPass& node, PropertyList& list, SpatialSettings& settings);
    void compile(const graph::CompileData& cd) override;  // the shifting kernel for the plan and the pairing
    uint32_t begin(SceneGpu&) override;
    uint32_t phase(uint32_t index) const override;
    gpu::ShaderVars vars(graph::RenderContext& ctx, const graph::RenderData& data, SceneGpu& scene,
                         uint32_t index) override;
    std::map<std::string, double> metrics() override;
    void load() override;
    void reflect(graph::RenderPassReflection& r) const override;

private:
    uint32_t shiftDispatches() const;  // 2k a round: shared, the shifts and their combinations; independent, the shifts
    uint32_t tileBits() const;         // pairing shared: log2 of the matchings' tile side

    std::string mPairing = "shared";
    SpatialSettings& mSettings;  // frameNeighbours set in begin()
    std::optional<uint32_t> mStillNeighbours;  // unset: `neighbours` in every frame
    uint32_t mStillAfter = 4;                  // still frames that keep `neighbours` before stillNeighbours applies
    uint64_t mStillNeighbourFrames = 0;
    std::string mMis = "defensive";
    std::string mSuffix = "cached";
    float mNeighbourConfidence = 0.f;  // 0: a neighbour's M as it is
    float mColourVariance = 1.f;  // 0: the pixel's estimate weighs the canonical as the resampling does
    std::string mEstimate = "expected";
    gpu::ComputePipelinePtr mFinalKernel;  // ghost/SpatialFinal.comp: the combinations (shared), the last dispatch
};

}  // namespace ghost::passes::restir
