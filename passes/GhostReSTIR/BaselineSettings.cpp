#include "BaselineSettings.h"

#include <algorithm>

#include "GhostReSTIRCommon.h"
#include "core/Error.h"
#include "scene/DensityPyramid.h"
#include "scene/Scene.h"

namespace ghost::passes::restir {

void BaselineSettings::declare(PropertyList& list, bool tilde, Scene* const* sceneOf, bool bounces) {
    scene = sceneOf;
    list.add("method", method, {"ghost", "baseline"}, "ReSTIR method (ghost: this paper; baseline: Lin et al. 2021)");
    if (bounces)
        list.add("maxBounces", maxBounces,
                 "Baseline: scattering vertices per path (default: the scene's); sizes the reservoirs, so set the "
                 "same value on the Initial, Temporal, Spatial and Shade passes")
            .range(1, 1024)
            .slider(1, 32)
            .shownAs([this] { return double(this->bounces()); })
            .visibleIf([this] { return baseline(); });
    if (!tilde) return;
    option(list, "tildeLevel", tildeLevel, 1,
           "Baseline: T~ of reuse, density pyramid level (release mSpatialVisibilityMipLevel: 1)")
        .range(0, 7);
    option(list, "tildeStep", tildeStep, 1.f,
           "Baseline: T~ of reuse, ray-marching step in voxels of that level (release: 1)")
        .range(0.05, 16.0)
        .slider(0.25, 4.0, true);
}

PropertyList::Property& BaselineSettings::option(PropertyList& list, const char* name, std::optional<uint32_t>& value,
                                                 uint32_t fallback, const char* description) const {
    return list.add(name, value, description)
        .shownAs([&value, fallback] { return double(value.value_or(fallback)); })
        .visibleIf([this] { return baseline(); });
}

PropertyList::Property& BaselineSettings::option(PropertyList& list, const char* name, std::optional<float>& value,
                                                 float fallback, const char* description) const {
    return list.add(name, value, description)
        .shownAs([&value, fallback] { return double(value.value_or(fallback)); })
        .visibleIf([this] { return baseline(); });
}

uint32_t BaselineSettings::bounces() const {
    if (*bounceSource) return **bounceSource;
    const Scene* s = scene ? *scene : nullptr;
    return s ? s->desc().render.maxBounces : 8;
}

void BaselineSettings::check(const std::string& pass, const std::string& type) const {
    if (baseline() && bounces() == 0)
        fail("pass '", pass, "' (", type, "): property 'maxBounces': method baseline needs at least 1 (its sample's "
             "first vertex)", *bounceSource ? "" : "; the scene's render.maxBounces is 0", ", got 0");
}

uint32_t BaselineSettings::reservoirBytes() const {
    if (!baseline()) return kReservoirBytes;
    return kBaselineReservoirBytes + kBaselineBounceBytes * (std::max(bounces(), 1u) - 1u);
}

std::shared_ptr<DensityPyramid> updatedPyramid(const gpu::DevicePtr& device, const SceneGpu& scene,
                                               gpu::CommandList& cmd, uint64_t frame, uint32_t levels) {
    auto pyramid = DensityPyramid::shared(device, scene, levels);
    pyramid->update(cmd, frame);
    return pyramid;
}

}  // namespace ghost::passes::restir
