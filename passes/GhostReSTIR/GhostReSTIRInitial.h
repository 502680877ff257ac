// GhostReSTIR-Initial: the candidates of Ghost ReSTIR (ALGORITHMS.md section 4). One null-scattering path per
// pixel from the shared sampler (shaders/path/NullScatteringPath.glsl: delta tracking, per-segment streams,
// NEE/phase MIS); every contribution event (NEE, emission at a tentative collision, a hit on an emitter, the
// environment) is a candidate in primary sample space with RIS weight luminance(F); weighted reservoir sampling
// keeps one. The reservoir (shaders/restir/GhostReservoir.glsl, 64 bytes) holds the path's stream key, the event,
// F, W and M = 1, and the sampler settings every later replay of the sample uses.
//
// Inputs:     none (needs a scene on the GPU)
// Outputs:    reservoirs  buffer, one GhostReservoir per pixel
// Properties: maxBounces (uint, the scene's render.maxBounces, else 8)  scattering vertices per path
//             mis        (string, "mis")  nee | phase | mis: which strategies reach emitters (as the PathTracer)
//             method     (string, "ghost")  the ReSTIR method (Baseline, Lin et al. 2021, is not written yet)
// Random streams: salted kSaltReSTIRInitial (pathStreams.glsl), so a PathTracer in the same graph is independent.
// Metrics: paths, discardedCandidates (non-finite), majorantViolations, collisionsPerPath, truncatedPaths and
//          per reason cut* (shaders/limits.glsl), since the last compile.
#pragma once

#include "GhostReSTIRCommon.h"
#include "PathSettings.h"

namespace ghost::passes {

class GhostReSTIRInitial : public restir::GhostPass {
public:
    GhostReSTIRInitial(gpu::DevicePtr device, const Properties& props);
    std::string type() const override { return "GhostReSTIR-Initial"; }
    graph::RenderPassReflection reflect(const graph::CompileData& data) const override;
    void execute(graph::RenderContext& ctx, const graph::RenderData& data) override;
    bool renderUI(Ui& ui) override;
    std::map<std::string, double> metrics() override;
    uint32_t maxBounces() const;

private:
    PathSettings mPath;  // maxBounces, mis: stored in every reservoir for its replays
    std::string mMethod = "ghost";
};

}  // namespace ghost::passes
