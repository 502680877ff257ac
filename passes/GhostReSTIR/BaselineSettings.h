// BaselineSettings: what the four GhostReSTIR passes need for their `method` property: ghost (this paper, the
// default) or baseline (Lin et al. 2021's volumetric ReSTIR, docs/algorithms.md section 3, docs/baseline-notes.md), the
// Baseline's transmittance settings with the release's defaults, its reservoir size, and the density pyramid its
// kernels read (shared by the passes rendering one scene; its previous-frame copy is the Baseline's history).
//
// Its properties (method; tildeLevel and tildeStep; maxBounces) are declared in BaselineSettings.cpp and listed
// per pass in README "Pass reference"; the Baseline's are shown in the editor for method baseline and written to a
// graph file only when set. maxBounces (B) sizes the reservoirs (36 + 12 (B - 1) bytes), so the four passes must
// agree: leave it unset to follow the scene, or set the same value on all four.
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
class Scene;
class SceneGpu;
}  // namespace ghost

namespace ghost::passes::restir {

// BaselineReservoir, std430 (shaders/restir/BaselineReservoir.glsl): the head, then 12 bytes per extra bounce.
constexpr uint32_t kBaselineReservoirBytes = 36, kBaselineBounceBytes = 12;

struct BaselineSettings {
    std::string method = "ghost";
    std::optional<uint32_t> tildeLevel;
    std::optional<float> tildeStep;
    std::optional<uint32_t> maxBounces;
    // Where B comes from: maxBounces, or the Initial pass's path settings; the scene for the default.
    const std::optional<uint32_t>* bounceSource = &maxBounces;
    Scene* const* scene = nullptr;

    // Adds `method`; with `tilde`, also tildeLevel and tildeStep; with `bounces`, maxBounces. `sceneOf` is where
    // the pass keeps its scene.
    void declare(PropertyList& list, bool tilde, Scene* const* sceneOf, bool bounces = true);
    // Adds a Baseline setting that is unset by default (the editor shows `fallback`, the release's value) and shown
    // only for method baseline.
    PropertyList::Property& option(PropertyList& list, const char* name, std::optional<uint32_t>& value,
                                   uint32_t fallback, const char* description) const;
    PropertyList::Property& option(PropertyList& list, const char* name, std::optional<float>& value, float fallback,
                                   const char* description) const;
    bool baseline() const { return method == "baseline"; }
    // B, scattering vertices per path of method baseline (the set value, else the scene's, else 8).
    uint32_t bounces() const;
    // Method baseline: throws naming `pass` when B is 0 (a Baseline sample has at least its first vertex).
    void check(const std::string& pass, const std::string& type) const;
    // The reservoir element size of the method (GhostReservoir, or BaselineReservoir with B - 1 bounces).
    uint32_t reservoirBytes() const;
    uint32_t level() const { return tildeLevel.value_or(1); }
    float step() const { return tildeStep.value_or(1.f); }
};

// The scene's density pyramid, updated for this frame (a rebuild when an animated volume changed frame), with at
// least `levels` levels.
std::shared_ptr<DensityPyramid> updatedPyramid(const gpu::DevicePtr& device, const SceneGpu& scene,
                                               gpu::CommandList& cmd, uint64_t frame, uint32_t levels);

}  // namespace ghost::passes::restir
