// BaselineInitial: GhostReSTIR-Initial's method baseline (kernel baseline/BaselineInitial.comp; docs/baseline-notes.md
// section 3): distance samples along the camera ray on a conservative pyramid level, each continued as a path of up to
// B vertices, every vertex a candidate. B is the node's maxBounces (PathSettings; the release ran 1, and 2 on its
// explosion); mis is unused (the Baseline samples lights only, NEE at every vertex). Its own settings (candidates,
// starLevel, neeLevel, neeStep, pyramidLevels, indirectLevel, rouletteFrom, and T~ of the reuse stages) are unset by
// default: the release's values.
#pragma once

#include "BaselineStage.h"

namespace ghost::passes::restir {

// BaselineInitial.comp's counters: pixels, candidates, discarded candidates, retargetLost, truncated walks, then
// pixels with a cut per reason.
constexpr uint32_t kBaselineInitialStatsCount = 5 + kCutReasons;

class BaselineInitial : public BaselineStage {
public:
    BaselineInitial(GhostPass& node, PropertyList& list, const PathSettings& path);
    const MaxBounces& bounces() const override { return mPath.maxBounces; }
    // The bounces of the path being traced, per pixel (BaselineReservoir's stride; head unused).
    void reflect(graph::RenderPassReflection& r) const override;
    gpu::ShaderVars vars(graph::RenderContext& ctx, const graph::RenderData& data, SceneGpu& scene,
                         uint32_t index) override;
    std::map<std::string, double> metrics() override;
    std::string status() const override;

private:
    uint32_t indirectLevel() const;  // mIndirectLevel, else starLevel + 1 within the pyramid

    const PathSettings& mPath;
    std::optional<uint32_t> mCandidates, mStarLevel, mNeeLevel, mPyramidLevels, mIndirectLevel, mRouletteFrom;
    std::optional<float> mNeeStep;
};

}  // namespace ghost::passes::restir
