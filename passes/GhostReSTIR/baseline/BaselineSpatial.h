// BaselineSpatial: GhostReSTIR-Spatial's method baseline (kernel baseline/BaselineSpatial.comp; Lin et al. 2021):
// neighbours + 1 taps including the pixel on an R2 sequence, depth-and-light copy, Talbot MIS (the release uses 3
// neighbours, radius 10). One dispatch per tap.
#pragma once

#include "BaselineStage.h"

namespace ghost::passes::restir {

struct SpatialSettings;

class BaselineSpatial : public BaselineReuseStage {
public:
    BaselineSpatial(GhostPass& node, PropertyList& list, const SpatialSettings& settings);
    uint32_t begin(SceneGpu& scene) override;
    std::map<std::string, double> metrics() override { return reuseMetrics("neighbourShifts"); }

private:
    const SpatialSettings& mSettings;
};

}  // namespace ghost::passes::restir
