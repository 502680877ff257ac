// BaselineTemporal: GhostReSTIR-Temporal's method baseline (kernel baseline/BaselineTemporal.comp; Lin et al. 2021):
// the sample's first vertex reprojected, depth and light sample copied, Talbot MIS with last frame's camera and
// density (the pyramid's previous copy). One dispatch.
#pragma once

#include "BaselineStage.h"

namespace ghost::passes::restir {

class BaselineTemporal : public BaselineReuseStage {
public:
    BaselineTemporal(GhostPass& node, PropertyList& list);
    std::map<std::string, double> metrics() override { return reuseMetrics("temporalSamples"); }
};

}  // namespace ghost::passes::restir
