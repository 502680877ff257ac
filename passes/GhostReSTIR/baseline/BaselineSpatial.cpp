#include "BaselineSpatial.h"

#include "GhostReSTIR/GhostReSTIRSpatial.h"

namespace ghost::passes::restir {

BaselineSpatial::BaselineSpatial(GhostPass& node, PropertyList& list, const SpatialSettings& settings)
    : BaselineReuseStage(node, "BaselineSpatial.comp"), mSettings(settings) {
    declareReuse(list, true);
}

uint32_t BaselineSpatial::begin(SceneGpu&) { return mSettings.neighbours + 1; }

}  // namespace ghost::passes::restir
