// PathSettings: the settings of the shared path sampler (shaders/path/NullScatteringPath.glsl, PathParams) that
// passes tracing paths expose as properties, declared once: maxBounces (scattering vertices per path; unset: the
// scene's render.maxBounces, else 8; 0 to 1024) and mis (nee | phase | mis: which strategies reach emitters), and
// the push constants of the sampler's kernels (setPushConstants: the PathTracer's and GhostReSTIR-Initial's).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "core/PropertyList.h"
#include "gpu/Gpu.h"

namespace ghost {
class Scene;
}
namespace ghost::graph {
struct RenderContext;
}

namespace ghost::passes {

// The property maxBounces, B, scattering vertices per path: the one declaration of it, for every pass that has it
// (the path sampler's passes through PathSettings; the Baseline's reuse passes, whose reservoirs it sizes, through
// passes/GhostReSTIR/baseline/BaselineStage.h). Unset, it follows the scene's render.maxBounces (8 without a scene).
struct MaxBounces {
    std::optional<uint32_t> value;

    // B for a pass rendering `scene` (may be null).
    uint32_t of(const Scene* scene) const;
    // Adds maxBounces to `list`: `least` to 1024 (a slider up to `sliderTop`), showing B while unset; `scene` is where
    // the pass keeps its scene.
    PropertyList::Property& declare(PropertyList& list, Scene* const* scene, uint32_t least, uint32_t sliderTop,
                                    const char* description);
};

struct PathSettings {
    MaxBounces maxBounces;
    std::string mis = "mis";

    // Adds maxBounces and mis to a pass's list; `scene` is where the pass keeps its scene (for the default shown).
    void declare(PropertyList& list, Scene* const* scene);
    // kMisNee, kMisPhase or kMisBoth (shaders/directLighting.glsl).
    uint32_t misMode() const;
    // The push constants every kernel tracing paths with the sampler declares: pc.frame and pc.seed (the random
    // streams), pc.maxBounces and pc.misMode.
    void setPushConstants(gpu::ShaderVars& vars, const graph::RenderContext& ctx, const Scene* scene) const;
};

}  // namespace ghost::passes
