#include "BaselineShade.h"

namespace ghost::passes::restir {

BaselineShade::BaselineShade(GhostPass& node, PropertyList& list) : BaselineReuseStage(node, "BaselineShade.comp") {
    declareReuse(list, false);
}

std::map<std::string, double> BaselineShade::metrics() {
    const auto& v = mNode.counters(true);
    std::map<std::string, double> m = {{"nonFiniteEstimates", double(v[0])}, {"truncatedWalks", double(v[1])}};
    addCutMetrics(m, "Pixels", &v[2]);
    return m;
}

}  // namespace ghost::passes::restir
