// ErrorMeasure: the error of an image against a reference, per pixel and as scalars, for equal-time comparisons.
//   MAPE    = mean over pixels and RGB channels of |x - r| / (r + 0.01)
//   relMSE  = mean over pixels and RGB channels of (x - r)^2 / (r^2 + 0.01)
// The reference is a graph input or an EXR file (same size as the output resolution). Scalars are reduced on
// the GPU per workgroup and summed on the CPU when the frame has completed; ghost-render writes them to the
// profile's metadata.
//
// Inputs:     input      float 2D texture (the image to measure)
//             reference  float 2D texture (optional; used when connected, else referenceFile)
// Outputs:    error      rgba32f per-pixel MAPE term per channel (alpha: the pixel's mean over RGB)
// Properties: declared in ErrorMeasure.cpp; README "Pass reference" (ghost-render --list-passes --properties).
#pragma once

#include <map>

#include "graph/RenderPass.h"

namespace ghost::passes {

class ErrorMeasure : public graph::RenderPass {
public:
    ErrorMeasure(gpu::DevicePtr device, const Properties& props);
    std::string type() const override { return "ErrorMeasure"; }
    graph::RenderPassReflection reflect(const graph::CompileData& data) const override;
    void execute(graph::RenderContext& ctx, const graph::RenderData& data) override;
    bool renderUI(Ui& ui) override;

    struct Metrics {
        double mape = 0, relMse = 0;
        uint64_t frame = 0;
        bool valid = false;
    };
    // The measurements of the last submitted frame (waits for it to complete).
    Metrics lastMetrics() const { return reduce(mPartials.read()); }
    std::map<std::string, double> metrics() override;

private:
    // Per-workgroup partial sums (MAPE, relMSE, two unused) of one frame.
    struct Partial {
        float mape, relMse, unused[2];
    };
    Metrics reduce(const gpu::GpuReadback<Partial>::Snapshot& partials) const;

    std::string mReferenceFile;
    gpu::TexturePtr mReferenceTexture;
    gpu::ComputePipelinePtr mKernel;
    gpu::GpuReadback<Partial> mPartials;
    double mPixels = 0;
};

}  // namespace ghost::passes
