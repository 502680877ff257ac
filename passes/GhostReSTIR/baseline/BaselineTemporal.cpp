#include "BaselineTemporal.h"

namespace ghost::passes::restir {

BaselineTemporal::BaselineTemporal(GhostPass& node, PropertyList& list)
    : BaselineReuseStage(node, "BaselineTemporal.comp") {
    declareReuse(list, true);
}

}  // namespace ghost::passes::restir
