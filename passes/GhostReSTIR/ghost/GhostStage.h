// GhostStage: what the four delegates of method ghost (this paper, docs/algorithms.md section 4) share: the
// reservoir's size (its layout is documented in shaders/restir/GhostReservoir.glsl), the node they work for and
// their main kernel (passes/GhostReSTIR/ghost/<Stage>.comp; those that trace paths built for how the plan's samples
// are drawn, their density lookup and camera shift: GhostReSTIR-Initial decides and publishes it, the reuse passes
// read it), and the counters of the two reuse passes' shifts.
#pragma once

#include <map>

#include "GhostReSTIR/GhostReSTIRCommon.h"
#include "scene/SceneGpu.h"

namespace ghost::passes::restir {

constexpr uint32_t kReservoirBytes = 128;  // GhostReservoir, std430 (shaders/restir/GhostReservoir.glsl)

// How the reuse passes' shifts ended (shaders/restir/GhostShift.glsl kShift*, GHOST_COUNT_SHIFT): one word per
// outcome, then successful shifts by |log2| of how far the shifted target moved (p_offset |J| / p_base), for
// samples shifted by replay alone and for mapped ones (a reconnection or a camera segment that keeps its end).
constexpr uint32_t kShiftOutcomes = 8, kShiftRatioBins = 6;
constexpr uint32_t kShiftStatsWords = kShiftOutcomes + 2 * kShiftRatioBins;
// The cost of a pass's shifts (GhostShift.glsl GHOST_COUNT_SHIFT_COST: kShiftCostWords words).
constexpr uint32_t kShiftCostWords = 7;
// The counters of the two reuse passes (ghost/Temporal.comp, ghost/Spatial.comp; GhostShift.glsl kReuse*):
// 7 + kCutReasons words of the pass's own (word 6 + kCutReasons: Spatial's pairing mismatches), the forward shifts' outcomes, the inverse shifts' outcomes, the shifts'
// cost.
constexpr uint32_t kReuseForwardShifts = 7 + kCutReasons;
constexpr uint32_t kReuseCost = kReuseForwardShifts + 2 * kShiftStatsWords;
constexpr uint32_t kReuseStatsCount = kReuseCost + kShiftCostWords;

// The metrics of a reuse pass's counters: `shifted` (the samples shifted here: temporalSamples, neighbourShifts),
// failedShifts, replayCollisions, truncatedReplays and cut*, reconnectionShifts, failedReconnectionShifts;
// shift.<outcome> and shiftRatio.<replay|mapped>.<bin> of the forward shifts, inverseShift.* and
// inverseShiftRatio.* of the inverse ones; shifts, shiftSegments (segments they traced), segmentsPerShift, and
// laneOccupancy where the device compiles with GHOST_LANE_STATS.
std::map<std::string, double> reuseShiftMetrics(const char* shifted, const std::vector<uint32_t>& counters);

class GhostStage : public StageMethod {
public:
    uint32_t reservoirBytes() const override { return kReservoirBytes; }
    void load() override {
        if (!mReplays) mKernel = createGhostKernel(mNode.device(), "ghost/" + mFile);
    }
    // A main kernel that replays paths is built for the way the plan's samples are drawn (publishedReplaySettings).
    void compile(const graph::CompileData& cd) override {
        if (mReplays) useReplay(publishedReplaySettings(cd));
    }

protected:
    // `replays`: the main kernel traces paths with replayable lookups (GHOST_REPLAYABLE_LOOKUP), so it is built
    // per ReplaySettings (useReplay) when the plan compiles.
    GhostStage(GhostPass& node, std::string kernel, bool replays = false)
        : mNode(node), mFile(std::move(kernel)), mReplays(replays) {}
    // mKernel becomes the main kernel built for `settings` (and `extra` defines), the one built before when there is
    // one.
    void useReplay(ReplaySettings settings, std::vector<gpu::ShaderDefine> extra = {}) {
        mReplay = settings;
        mKernel = replayKernel(mFile, settings, std::move(extra));
    }
    // The kernel `file` of ghost/ for `settings`, `extra` defines and the scene's kind (sceneKernelDefines: every
    // replaying kernel traces the scene), kept once built.
    gpu::ComputePipelinePtr replayKernel(const std::string& file, ReplaySettings settings,
                                         std::vector<gpu::ShaderDefine> extra = {}) {
        std::vector<gpu::ShaderDefine> defines = std::move(extra);
        for (auto& d : sceneKernelDefines(mNode.scene())) defines.push_back(std::move(d));
        if (settings.stochasticLookup) defines.push_back({"GHOST_REPLAY_STOCHASTIC", ""});
        if (settings.cameraCopy) defines.push_back({"GHOST_SHIFT_CAMERA_COPY", ""});
        if (settings.collisionEmission) defines.push_back({"GHOST_COLLISION_EMISSION", ""});
        const std::string path = "ghost/" + file;
        return mBuilt.get(path, std::move(defines), [&](std::vector<gpu::ShaderDefine> d) {
            return createGhostKernel(mNode.device(), path, std::move(d));
        });
    }

    GhostPass& mNode;
    gpu::ComputePipelinePtr mKernel;
    ReplaySettings mReplay;  // what the replaying kernels are built for (this plan's samples)

private:
    std::string mFile;
    bool mReplays;
    gpu::PipelineVariants mBuilt;  // replayKernel's
};

}  // namespace ghost::passes::restir
