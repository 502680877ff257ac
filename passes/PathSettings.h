// PathSettings: the settings of the shared path sampler (shaders/path/NullScatteringPath.glsl, PathParams) that
// passes tracing paths expose as properties, declared once: maxBounces (scattering vertices per path; unset: the
// scene's render.maxBounces, else 8; 0 to 1024) and mis (nee | phase | mis: which strategies reach emitters).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "core/PropertyList.h"

namespace ghost {
class Scene;
}

namespace ghost::passes {

struct PathSettings {
    std::optional<uint32_t> maxBounces;
    std::string mis = "mis";

    // Adds maxBounces and mis to a pass's list; `scene` is where the pass keeps its scene (for the default shown).
    void declare(PropertyList& list, Scene* const* scene);
    uint32_t maxBouncesFor(const Scene* scene) const;
    // kMisNee, kMisPhase or kMisBoth (shaders/directLighting.glsl).
    uint32_t misMode() const;
};

}  // namespace ghost::passes
