// ExecutionPlan: what GraphCompiler produces. A flat list of passes in execution order, each with its field ->
// resource bindings, the hazards against earlier passes (where the command list will place barriers) and a
// timer slot; and the resources with their sizes, formats, lifetimes and, for history fields and the sources of
// history edges, the pair the plan swaps at the start of every frame ([0] is written this frame, [1] holds last
// frame's; after a frame, [0] is what it wrote). execute() walks it without analysis.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/Profiler.h"
#include "gpu/Gpu.h"
#include "graph/RenderPass.h"

namespace ghost::graph {

struct PlannedResource {
    std::string name;  // "Pass.field" of the producer
    ResourceKind kind = ResourceKind::Texture2D;
    gpu::Format format = gpu::Format::RGBA32Float;
    Field::Extent extent;
    bool history = false;     // double-buffered and swapped each frame (a history field or history edge source)
    bool persistent = false;  // contents kept across frames
    size_t firstUse = 0, lastUse = 0;  // indices into the plan's passes; lastUse = size() for marked outputs
    gpu::TexturePtr textures[2];       // [0] this frame's, [1] last frame's (history only)
    gpu::BufferPtr buffers[2];
};

enum class HazardKind { ReadAfterWrite, WriteAfterRead, WriteAfterWrite };
const char* hazardName(HazardKind k);

struct Hazard {
    size_t resource;
    size_t earlierPass;
    HazardKind kind;
};

struct FieldBinding {
    std::string field;
    size_t resource;
    bool reads = false, writes = false;
    bool previousFrame = false;  // the input of a history edge: bound to the resource's last-frame copy [1]
};

struct PlannedHistoryEdge {
    std::string from, to;  // "Pass.field"
    size_t resource;       // the source's pair
};

struct PlannedPass {
    std::string name, type;
    RenderPass* pass = nullptr;
    RenderPassReflection reflection;
    std::vector<FieldBinding> bindings;
    std::vector<Hazard> hazards;
    uint32_t timerScope = 0;
};

class ExecutionPlan {
public:
    ExecutionPlan(gpu::DevicePtr device, std::string graphName, uint64_t graphVersion, uint32_t width, uint32_t height);

    // Swaps history pairs (zeroing last frame's copies when history is invalid), then records every pass into
    // ctx.cmd with GPU timestamps and CPU scopes around each.
    void execute(RenderContext& ctx, Profiler* profiler);
    // Moves finished GPU timings into the profiler; wait = true blocks for all of them (end of a run).
    void collectTimings(Profiler& profiler, bool wait);
    // The next frame is told its history is invalid.
    void resetHistory() { mHistoryValid = false; mFrame = 0; }
    bool historyValid() const { return mHistoryValid; }

    const std::string& graphName() const { return mGraphName; }
    uint64_t graphVersion() const { return mGraphVersion; }
    uint32_t width() const { return mWidth; }
    uint32_t height() const { return mHeight; }
    uint64_t framesExecuted() const { return mFrame; }
    const std::vector<PlannedPass>& passes() const { return mPasses; }
    const std::vector<PlannedResource>& resources() const { return mResources; }
    const std::vector<std::string>& culledPasses() const { return mCulled; }
    const std::vector<std::string>& outputs() const { return mOutputNames; }
    const std::vector<PlannedHistoryEdge>& historyEdges() const { return mHistoryEdges; }
    gpu::TexturePtr outputTexture(const std::string& name) const;
    // Any pass's texture field ("Pass.field"), for debugging views; null if absent.
    gpu::TexturePtr fieldTexture(const std::string& name) const;
    std::string describe() const;
    static std::string eventName(const std::string& graph, const std::string& pass, const char* kind);

    // Filled by GraphCompiler.
    std::vector<PlannedPass> mPasses;
    std::vector<PlannedResource> mResources;
    std::vector<std::string> mCulled;
    std::vector<std::string> mOutputNames;
    std::vector<size_t> mOutputResources;
    std::vector<PlannedHistoryEdge> mHistoryEdges;
    // The passes' kernels built while compiling (PipelineBatch): how many, how many new to the device, how long.
    gpu::PipelineBatchStats mKernelBuild;
    void createTimer();

private:
    void clear(gpu::CommandList& cmd, PlannedResource& r, int copy);
    void beginFrameResources(gpu::CommandList& cmd);
    gpu::DevicePtr mDevice;
    std::string mGraphName;
    uint64_t mGraphVersion;
    uint32_t mWidth, mHeight;
    uint64_t mFrame = 0;
    bool mHistoryValid = false;
    bool mCleared = false;
    std::unique_ptr<gpu::GpuTimer> mTimer;
    // Per GpuTimer frame (a ring far longer than the timer's latency): the runner's frame and the CPU start time.
    static constexpr size_t kFrameRing = 64;
    uint64_t mTimerFrameToGlobal[kFrameRing] = {};
    double mTimerFrameCpuStartUs[kFrameRing] = {};
    uint64_t mTimerFrames = 0;
};

}  // namespace ghost::graph
