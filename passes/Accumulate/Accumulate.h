// Accumulate: the running mean of its input over frames, restarted whenever the graph says its history is
// invalid (first frame after a compile, resize, graph switch, reset or cut) and when the runner asks accumulation
// to restart (RenderContext::restartAccumulation: the editor's camera moved, its scene animated). Non-finite input
// samples are discarded (the pixel keeps its mean) and counted.
// Metrics: frames (accumulated so far), discardedSamples (since the last restart).
//
// Inputs:     input    float 2D texture (a frame's estimate)
// Outputs:    output   rgba32f, the mean so far
// Properties: declared in Accumulate.cpp; README "Pass reference" (ghost-render --list-passes --properties).
#pragma once

#include "graph/RenderPass.h"

namespace ghost::passes {

class Accumulate : public graph::RenderPass {
public:
    Accumulate(gpu::DevicePtr device, const Properties& props);
    std::string type() const override { return "Accumulate"; }
    graph::RenderPassReflection reflect(const graph::CompileData& data) const override;
    void execute(graph::RenderContext& ctx, const graph::RenderData& data) override;
    bool renderUI(Ui& ui) override;
    std::map<std::string, double> metrics() override;

    uint32_t accumulatedFrames() const { return mCount; }
    // Non-finite samples discarded since the last restart, as of the last submitted frame (may wait for it).
    uint64_t discardedSamples() const { return mDiscarded.read().values[0]; }

private:
    std::string mMode = "infinite";
    uint32_t mFrames = 64;
    uint32_t mCount = 0;
    gpu::ComputePipelinePtr mKernel;
    gpu::GpuReadback<uint32_t> mDiscarded;  // one counter the kernel increments
};

}  // namespace ghost::passes
