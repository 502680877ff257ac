// BaselineSettings: what the four GhostReSTIR passes need for their `method` property: ghost (this paper, the
// default) or baseline (Lin et al. 2021's volumetric ReSTIR, ALGORITHMS.md section 3, docs/baseline-notes.md), the
// Baseline's transmittance settings with the release's defaults, its reservoir size, and the density pyramid its
// kernels read (shared by the passes rendering one scene; its previous-frame copy is the Baseline's history).
//
// Properties (shown in the editor for method baseline; written to a graph file only when set):
//   method      (string, "ghost")  ghost | baseline
//   tildeLevel  (uint, 1)          T~ of the reuse stages: pyramid level (release mSpatialVisibilityMipLevel)
//   tildeStep   (float, 1)         and step in voxels of that level (release tStepScale 1 at mip 1)
// The Initial pass adds its candidate settings (GhostReSTIRInitial.h).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "core/PropertyList.h"
#include "gpu/Gpu.h"

namespace ghost {
class DensityPyramid;
class SceneGpu;
}  // namespace ghost

namespace ghost::passes::restir {

constexpr uint32_t kBaselineReservoirBytes = 32;  // BaselineReservoir, std430 (shaders/restir/BaselineReservoir.glsl)

struct BaselineSettings {
    std::string method = "ghost";
    std::optional<uint32_t> tildeLevel;
    std::optional<float> tildeStep;

    // Adds `method`; with `tilde`, also tildeLevel and tildeStep.
    void declare(PropertyList& list, bool tilde);
    // Adds a Baseline setting that is unset by default (the editor shows `fallback`, the release's value) and shown
    // only for method baseline.
    PropertyList::Property& option(PropertyList& list, const char* name, std::optional<uint32_t>& value,
                                   uint32_t fallback, const char* description) const;
    PropertyList::Property& option(PropertyList& list, const char* name, std::optional<float>& value, float fallback,
                                   const char* description) const;
    bool baseline() const { return method == "baseline"; }
    // The reservoir element size of the method (GhostReservoir or BaselineReservoir).
    uint32_t reservoirBytes() const;
    uint32_t level() const { return tildeLevel.value_or(1); }
    float step() const { return tildeStep.value_or(1.f); }
};

// The scene's density pyramid, updated for this frame (a rebuild when an animated volume changed frame), with at
// least `levels` levels.
std::shared_ptr<DensityPyramid> updatedPyramid(const gpu::DevicePtr& device, const SceneGpu& scene,
                                               gpu::CommandList& cmd, uint64_t frame, uint32_t levels);

}  // namespace ghost::passes::restir
