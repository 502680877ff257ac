// Accumulate: the running mean of its input over frames, restarted whenever the graph says its history is
// invalid (first frame after a compile, resize, graph switch or explicit reset: camera, scene and property edits
// all reset it). Non-finite input samples are discarded (the pixel keeps its mean) and counted.
//
// Inputs:     input    float 2D texture (a frame's estimate)
// Outputs:    output   rgba32f, the mean so far
// Properties: mode   (string, "infinite")  infinite: average every frame; fixed: stop after `frames`; off: pass
//                                          the input through
//             frames (uint, 64)            frame count for mode "fixed"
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
    Properties properties() const override;

    uint32_t accumulatedFrames() const { return mCount; }
    // Non-finite samples discarded since the last reset (read back a frame or two late).
    uint64_t discardedSamples() const;

private:
    std::string mMode = "infinite";
    uint32_t mFrames = 64;
    uint32_t mCount = 0;
    gpu::ComputePipelinePtr mKernel;
    gpu::BufferPtr mDiscarded;          // device counter, one uint
    gpu::BufferPtr mDiscardedReadback;  // copied each frame
    std::shared_ptr<gpu::SubmissionTracker> mTracker;
    uint64_t mReadbackSubmission = 0;
};

}  // namespace ghost::passes
