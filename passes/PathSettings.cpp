#include "PathSettings.h"

#include <algorithm>

#include "scene/Scene.h"

namespace ghost::passes {

namespace {
const std::vector<std::string> kMisModes = {"nee", "phase", "mis"};  // order = kMisNee, kMisPhase, kMisBoth
}

void PathSettings::declare(PropertyList& list, Scene* const* scene) {
    list.add("maxBounces", maxBounces, "scattering vertices per path (default: the scene's)")
        .range(0, 1024)
        .slider(0, 128)
        .shownAs([this, scene] { return double(maxBouncesFor(*scene)); });
    list.add("mis", mis, kMisModes, "which strategies reach emitters");
}

uint32_t PathSettings::maxBouncesFor(const Scene* scene) const {
    if (maxBounces) return *maxBounces;
    return scene ? scene->desc().render.maxBounces : 8;
}

uint32_t PathSettings::misMode() const {
    return uint32_t(std::find(kMisModes.begin(), kMisModes.end(), mis) - kMisModes.begin());
}

}  // namespace ghost::passes
