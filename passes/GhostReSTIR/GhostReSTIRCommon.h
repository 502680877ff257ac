// GhostReSTIRCommon: what the four Ghost ReSTIR passes share: the reservoir's size (its layout is documented in
// shaders/restir/GhostReservoir.glsl), their kernels (passes/GhostReSTIR/*.comp) and the scene check. Their cut
// counters become metrics through passes/WalkCuts.h.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "BaselineSettings.h"
#include "WalkCuts.h"
#include "gpu/GpuReadback.h"
#include "graph/RenderPass.h"

namespace ghost {
class SceneGpu;
}

namespace ghost::passes::restir {

constexpr uint32_t kReservoirBytes = 128;  // GhostReservoir, std430 (shaders/restir/GhostReservoir.glsl)

// A kernel of passes/GhostReSTIR/.
gpu::ComputePipelinePtr createGhostKernel(const gpu::DevicePtr& device, const std::string& file);

// The scene on the GPU, or an error naming the pass; scenes with more than one volume are refused (the path
// sampler tracks volume 0).
SceneGpu& requireGhostScene(Scene* scene, const std::string& pass, const std::string& type);

// How the reuse passes' shifts ended (shaders/restir/GhostShift.glsl kShift*, GHOST_COUNT_SHIFT): one word per
// outcome, then successful shifts by |log2| of how far the shifted target moved (p_offset |J| / p_base), for
// samples shifted by replay alone and for mapped ones (a reconnection or a camera segment that keeps its end).
constexpr uint32_t kShiftOutcomes = 8, kShiftRatioBins = 6;
constexpr uint32_t kShiftStatsWords = kShiftOutcomes + 2 * kShiftRatioBins;
// Adds `prefix`.<outcome> and `prefix`Ratio.<replay|mapped>.<bin> for the block at `words`.
void addShiftMetrics(std::map<std::string, double>& m, const std::string& prefix, const uint32_t* words);
// The cost of a pass's shifts (GhostShift.glsl GHOST_COUNT_SHIFT_COST: kShiftCostWords words): shifts, shiftSegments
// (segments they traced), segmentsPerShift, and laneOccupancy where the device compiles with GHOST_LANE_STATS.
constexpr uint32_t kShiftCostWords = 7;
void addShiftCostMetrics(std::map<std::string, double>& m, const uint32_t* words);
// The counters of the two reuse passes (Temporal.comp, Spatial.comp; GhostShift.glsl kReuse*): 6 + kCutReasons words
// of the pass's own, the forward shifts' outcomes, the inverse shifts' outcomes, the shifts' cost.
constexpr uint32_t kReuseForwardShifts = 6 + kCutReasons;
constexpr uint32_t kReuseCost = kReuseForwardShifts + 2 * kShiftStatsWords;
constexpr uint32_t kReuseStatsCount = kReuseCost + kShiftCostWords;
// shift.*, shiftRatio.*, inverseShift.*, inverseShiftRatio.* and the cost metrics from a reuse pass's counters.
void addReuseShiftMetrics(std::map<std::string, double>& m, const std::vector<uint32_t>& counters);

// A 64-bit counter the kernels keep as two words (low, high).
inline double counter64(const uint32_t* words) { return double(uint64_t(words[0]) | (uint64_t(words[1]) << 32)); }

// What every Ghost ReSTIR pass has: the scene, its main kernel, and counters its kernels add to since the last
// compile (read back without stalling a frame).
class GhostPass : public graph::RenderPass {
public:
    GhostPass(gpu::DevicePtr device, const std::string& type, uint32_t counters)
        : RenderPass(std::move(device)), mStats(mDevice, counters, type + ".stats") {}
    void compile(const graph::CompileData&) override { mResetStats = true; }
    void setScene(Scene* scene) override { mScene = scene, mPyramid.reset(); }

protected:
    // The scene on the GPU (requireGhostScene), with the counters zeroed on the first frame after a compile
    // (`restarted` then says so, for counters of the pass's own).
    SceneGpu& beginFrame(graph::RenderContext& ctx, bool* restarted = nullptr);
    // The last completed counters when `wait` is false (the UI), else the newest submitted ones (metrics).
    const std::vector<uint32_t>& counters(bool wait) const { return wait ? mStats.read().values : mStats.latest().values; }

    // Method baseline: the kernel passes/GhostReSTIR/<file> (made on first use) with the scene and the density
    // pyramid (updated for this frame, at least `levels` levels) bound, and the pass's counters as "Stats".
    gpu::ShaderVars baselineVars(graph::RenderContext& ctx, SceneGpu& scene, const char* file, uint32_t levels = 1);

    Scene* mScene = nullptr;
    gpu::ComputePipelinePtr mKernel;
    gpu::GpuReadback<uint32_t> mStats;
    BaselineSettings mBaseline;                // the `method` property, and the Baseline's T~ settings
    std::shared_ptr<DensityPyramid> mPyramid;  // method baseline: the scene's pyramid (held while the pass uses it)
    gpu::ComputePipelinePtr mBaselineKernel;

private:
    bool mResetStats = true;
};

}  // namespace ghost::passes::restir
