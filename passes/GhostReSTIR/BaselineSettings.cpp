#include "BaselineSettings.h"

#include "GhostReSTIRCommon.h"
#include "scene/DensityPyramid.h"

namespace ghost::passes::restir {

void BaselineSettings::declare(PropertyList& list, bool tilde) {
    list.add("method", method, {"ghost", "baseline"}, "ReSTIR method (ghost: this paper; baseline: Lin et al. 2021)");
    if (!tilde) return;
    option(list, "tildeLevel", tildeLevel, 1, "Baseline: T~ of reuse, density pyramid level (release: 1)").range(0, 7);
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

uint32_t BaselineSettings::reservoirBytes() const {
    return baseline() ? kBaselineReservoirBytes : kReservoirBytes;
}

std::shared_ptr<DensityPyramid> updatedPyramid(const gpu::DevicePtr& device, const SceneGpu& scene,
                                               gpu::CommandList& cmd, uint64_t frame, uint32_t levels) {
    auto pyramid = DensityPyramid::shared(device, scene, levels);
    pyramid->update(cmd, frame);
    return pyramid;
}

}  // namespace ghost::passes::restir
