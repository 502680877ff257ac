#include "PathSettings.h"

#include <algorithm>

#include "gpu/ShaderVars.h"
#include "graph/RenderPass.h"
#include "scene/Scene.h"

namespace ghost::passes {

namespace {
const std::vector<std::string> kMisModes = {"nee", "phase", "mis"};  // order = kMisNee, kMisPhase, kMisBoth
}

uint32_t MaxBounces::of(const Scene* scene) const {
    if (value) return *value;
    return scene ? scene->desc().render.maxBounces : 8;
}

PropertyList::Property& MaxBounces::declare(PropertyList& list, Scene* const* scene, uint32_t least,
                                            uint32_t sliderTop, const char* description) {
    return list.add("maxBounces", value, description)
        .range(least, 1024)
        .slider(least, sliderTop)
        .shownAs([this, scene] { return double(of(*scene)); });
}

void PathSettings::declare(PropertyList& list, Scene* const* scene) {
    maxBounces.declare(list, scene, 0, 128, "scattering vertices per path (default: the scene's)");
    list.add("mis", mis, kMisModes, "which strategies reach emitters");
}

uint32_t PathSettings::misMode() const {
    return uint32_t(std::find(kMisModes.begin(), kMisModes.end(), mis) - kMisModes.begin());
}

void PathSettings::setPushConstants(gpu::ShaderVars& vars, const graph::RenderContext& ctx, const Scene* scene) const {
    vars["pc"]["frame"] = uint32_t(ctx.frame);
    vars["pc"]["seed"] = ctx.seed;
    vars["pc"]["maxBounces"] = maxBounces.of(scene);
    vars["pc"]["misMode"] = misMode();
}

}  // namespace ghost::passes
