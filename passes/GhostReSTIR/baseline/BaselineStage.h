// BaselineStage: what the four delegates of method baseline (Lin et al. 2021's volumetric ReSTIR,
// docs/algorithms.md section 3, docs/baseline-notes.md) share: the reservoir's size, B (scattering vertices per
// path), the density pyramid their kernels read (shared by the passes rendering one scene; its previous-frame copy
// is the Baseline's history), their kernel (passes/GhostReSTIR/baseline/Baseline<Stage>.comp, made on first use)
// and the settings of T~, the transmittance of reuse.
//
// The Baseline's properties are unset by default (the editor shows the release's value) and shown only while the
// node runs method baseline. B sizes the reservoirs (36 + 12 (B - 1) bytes), so the four passes must agree: the
// Initial pass's B is its maxBounces (PathSettings, shared with method ghost); the three reuse passes declare
// maxBounces of their own (BaselineReuseStage): leave them unset to follow the scene, or set the same value on all
// four (a graph where they differ is refused naming both sizes).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "GhostReSTIR/GhostReSTIRCommon.h"
#include "PathSettings.h"

namespace ghost {
class DensityPyramid;
}

namespace ghost::passes::restir {

// BaselineReservoir, std430 (shaders/restir/BaselineReservoir.glsl): the head, then 12 bytes per extra bounce.
constexpr uint32_t kBaselineReservoirBytes = 36, kBaselineBounceBytes = 12;

// The counters of BaselineTemporal.comp and BaselineSpatial.comp: samples taken, failed shifts, truncated walks, then
// pixels with a cut per reason.
constexpr uint32_t kBaselineReuseStatsCount = 3 + kCutReasons;

// The scene's density pyramid, updated for this frame (a rebuild when an animated volume changed frame), with at
// least `levels` levels.
std::shared_ptr<DensityPyramid> updatedPyramid(const gpu::DevicePtr& device, const SceneGpu& scene,
                                               gpu::CommandList& cmd, uint64_t frame, uint32_t levels);

class BaselineStage : public StageMethod {
public:
    // 36 + 12 (B - 1) bytes.
    uint32_t reservoirBytes() const override;
    // B, the maxBounces the stage follows.
    virtual const MaxBounces& bounces() const = 0;
    // Builds the kernel for the scene's kind (sceneKernelDefines), inside the plan's kernel batch.
    void compile(const graph::CompileData&) override;

protected:
    BaselineStage(GhostPass& node, std::string kernel) : mNode(node), mFile(std::move(kernel)) {}
    uint32_t bounceCount() const { return bounces().of(mNode.scene()); }
    // The kernel with the scene and the density pyramid (updated for this frame, at least `levels` levels) bound, and
    // its push constants frame, seed and maxBounces; throws naming the pass when B is 0 (a Baseline sample has at
    // least its first vertex).
    gpu::ShaderVars kernelVars(graph::RenderContext& ctx, SceneGpu& scene, uint32_t levels = 1);
    // A Baseline setting that is unset by default (the editor shows `fallback`, the release's value) and shown only
    // while the node runs this delegate.
    PropertyList::Property& option(PropertyList& list, const char* name, std::optional<uint32_t>& value,
                                   uint32_t fallback, const char* description) const;
    PropertyList::Property& option(PropertyList& list, const char* name, std::optional<float>& value, float fallback,
                                   const char* description) const;
    bool shown() const { return mNode.runs(*this); }

    // T~ of reuse: tildeLevel and tildeStep (declareTilde), set as pc.tildeLevel and pc.tildeStep (setTilde).
    void declareTilde(PropertyList& list);
    void setTilde(gpu::ShaderVars& vars) const;

    GhostPass& mNode;
    std::shared_ptr<DensityPyramid> mPyramid;  // the scene's pyramid (held while the pass uses it)

private:
    std::string mFile;
    gpu::ComputePipelinePtr mKernel;
    gpu::PipelineVariants mBuilt;  // compile()'s
    std::optional<uint32_t> mTildeLevel;
    std::optional<float> mTildeStep;
};

// A reuse stage's delegate (Temporal, Spatial, Shade): B is its own maxBounces, declared with T~ (`tilde`) by
// declareReuse; each dispatch runs the one kernel with the same variables.
class BaselineReuseStage : public BaselineStage {
public:
    const MaxBounces& bounces() const override { return mBounces; }
    // kernelVars, with T~ where the stage has it.
    gpu::ShaderVars vars(graph::RenderContext& ctx, const graph::RenderData& data, SceneGpu& scene,
                         uint32_t index) override;

protected:
    using BaselineStage::BaselineStage;
    void declareReuse(PropertyList& list, bool tilde);
    // The metrics of the Temporal and Spatial kernels' counters: `shifted` (the samples taken: temporalSamples,
    // neighbourShifts), failedShifts, truncatedWalks and cut*.
    std::map<std::string, double> reuseMetrics(const char* shifted) const;

private:
    MaxBounces mBounces;
    bool mTilde = false;
};

}  // namespace ghost::passes::restir
