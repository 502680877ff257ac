// GhostReSTIR-Spatial: spatial reuse of Ghost ReSTIR (ALGORITHMS.md section 4). Each pixel resamples from k
// random neighbours within a radius, shifted here by random replay in null-scattering primary sample space
// (Jacobian 1), with pairwise MIS against its own (canonical) sample; background pixels (no surface, no volume on
// the camera ray) keep their sample. The kernel (Spatial.comp) states the weights; one dispatch per neighbour and
// one for the canonical sample, so each dispatch traces at most two paths.
//
// Inputs:     reservoirs  buffer, the reservoirs to reuse (GhostReSTIR-Temporal or -Initial)
//             posW        rgba32f, the G-buffer's world positions (GBuffer.posW; w < 0 marks a miss)
// Outputs:    reused      buffer, the resampled reservoirs
// Properties: enabled    (bool, true)   off: the input is copied through
//             neighbours (uint, 3)      k, 1 to 8
//             radius     (float, 20)    pixels
//             rounds     (uint, 1)      1 or 2 (the second reuses the first's output)
//             method     (string, "ghost")  ghost | baseline (Lin et al. 2021: BaselineSpatial.comp, neighbours + 1
//                        taps including the pixel on an R2 sequence, depth-and-light copy, Talbot MIS; the release
//                        uses 3 neighbours, radius 10); tildeLevel, tildeStep: its T~ (BaselineSettings.h)
// Metrics: neighbourShifts, failedShifts, replayCollisions, truncatedReplays and per reason cut*
//          (shaders/limits.glsl), since the last compile.
#pragma once

#include "GhostReSTIRCommon.h"

namespace ghost::passes {

class GhostReSTIRSpatial : public restir::GhostPass {
public:
    GhostReSTIRSpatial(gpu::DevicePtr device, const Properties& props);
    std::string type() const override { return "GhostReSTIR-Spatial"; }
    graph::RenderPassReflection reflect(const graph::CompileData& data) const override;
    void execute(graph::RenderContext& ctx, const graph::RenderData& data) override;
    bool renderUI(Ui& ui) override;
    std::map<std::string, double> metrics() override;

private:
    bool mEnabled = true;
    uint32_t mNeighbours = 3;
    float mRadius = 20.f;
    uint32_t mRounds = 1;
};

}  // namespace ghost::passes
