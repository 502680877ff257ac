// BaselineShade: GhostReSTIR-Shade's method baseline (kernel baseline/BaselineShade.comp; Lin et al. 2021): F
// evaluated with the exact transmittance T at full resolution, times W = wSum / (p_hat M).
#pragma once

#include "BaselineStage.h"

namespace ghost::passes::restir {

class BaselineShade : public BaselineReuseStage {
public:
    BaselineShade(GhostPass& node, PropertyList& list);
    std::map<std::string, double> metrics() override;
};

}  // namespace ghost::passes::restir
