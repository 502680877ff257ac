// GraphRunner: drives frames of one render graph: compiles it when it is stale (structure changed, resolution
// changed, scene changed), keeps two frames in flight on alternating command lists, feeds the profiler, and
// reads outputs back. ghost-render and the editor both render through it.
#pragma once

#include <memory>
#include <string>

#include "core/Image.h"
#include "core/Profiler.h"
#include "graph/ExecutionPlan.h"
#include "graph/GraphCompiler.h"
#include "graph/RenderGraph.h"

namespace ghost::graph {

class GraphRunner {
public:
    GraphRunner(gpu::DevicePtr device, RenderGraph& graph, Profiler* profiler = nullptr);
    ~GraphRunner();

    void setResolution(uint32_t width, uint32_t height);
    void setScene(Scene* scene);
    void setSeed(uint32_t seed) { mSeed = seed; }
    void setTime(double seconds) { mTime = seconds; }
    // Frame k after a compile or reset draws the random numbers of frame `offset + k`: a render of frames [A, B)
    // of a sequence (ghost-render --sample-range) gives exactly what frames A .. B-1 of a full render would.
    void setFrameOffset(uint64_t offset) { mFrameOffset = offset; }
    // A discontinuity (camera cut, scene jump, graph switch): the next frame starts with invalid history, so
    // temporal passes drop last frame's data and accumulation restarts.
    void resetHistory();
    // Continuous motion (the editor's camera moved, the scene animated): the next frame restarts accumulation
    // (RenderContext::restartAccumulation) but keeps temporal history, which passes reproject.
    void restartAccumulation() { mRestartAccumulation = true; }

    // Compiles if needed (throws ghost::Error on a bad graph), records and submits one frame.
    void renderFrame();
    // The same into a command list the caller submits (the editor's frame). A recompile then waits for the
    // device, since the caller's earlier frames may still use the old plan's resources.
    void recordFrame(gpu::CommandList& cmd);
    // Waits for the GPU and moves every pending GPU timing into the profiler.
    void finish();
    // Recompile now (e.g. to report errors early); returns the plan.
    ExecutionPlan& compile();

    ExecutionPlan* plan() { return mPlan.get(); }
    RenderGraph& graph() { return mGraph; }
    uint64_t framesRendered() const { return mGlobalFrame; }
    // CPU time of the last frame: waiting for its command list to be free, recording the plan, submitting, and
    // collecting finished GPU timings into the profiler.
    struct FrameCpuTimes {
        double waitMs = 0, recordMs = 0, submitMs = 0, collectMs = 0;
    };
    const FrameCpuTimes& lastFrameCpuTimes() const { return mLastTimes; }
    uint32_t width() const { return mWidth; }
    uint32_t height() const { return mHeight; }
    // The texture of a marked output after the frames rendered so far (waits for the GPU).
    Image readOutput(const std::string& name);

private:
    bool stale() const;
    void record(gpu::CommandList& cmd);
    gpu::DevicePtr mDevice;
    RenderGraph& mGraph;
    Profiler* mProfiler;
    std::unique_ptr<ExecutionPlan> mPlan;
    std::unique_ptr<gpu::CommandList> mLists[2];
    uint32_t mWidth = 64, mHeight = 64;
    Scene* mScene = nullptr;
    bool mSceneChanged = false;
    uint32_t mSeed = 0;
    double mTime = 0;
    uint64_t mGlobalFrame = 0;
    uint64_t mFrameOffset = 0;
    bool mRestartAccumulation = false;
    FrameCpuTimes mLastTimes;
    bool mExternalLists = false;
};

}  // namespace ghost::graph
