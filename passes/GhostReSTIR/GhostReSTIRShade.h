// GhostReSTIR-Shade: the pixel estimate F(Y) * W of each reservoir, or the expected estimate a reservoir keeps
// (restir/GhostReservoir.glsl reservoirEstimate: the same luminance, the colour averaged over the choices that led
// to it) (docs/algorithms.md section 4: Ghost ReSTIR needs
// no re-tracing with another transmittance), and debug images of the reservoirs. With verifyTarget on, each
// pixel's sample is also replayed in the pixel's own domain and its target compared with the stored one (the
// consistency check of docs/algorithms.md section 6; it costs one path per pixel; host side ghost/GhostShade.*).
//
// Inputs:     reservoirs        buffer (GhostReSTIR-Spatial.reused, -Temporal or -Initial)
//             estimate          rgba32f, optional (GhostReSTIR-Spatial.estimate; method ghost): where its alpha is
//                               1, color is it (the expected value of F * W over the last resampling's choice)
// Outputs:    color             rgba32f, F * W (or the estimate)
//             debugM            rgba32f, the reservoir's confidence M (grey)
//             debugW            rgba32f, its contribution weight W
//             debugPathLength   rgba32f, the sample's path length (scattering vertices)
//             debugShiftFailed  rgba32f, 1 where the last temporal shift into the pixel failed
//             debugReconnection rgba32f, the sample's reconnection vertex index k (0: shifted by replay alone)
// Properties: declared in ghost/GhostShade.cpp and baseline/BaselineStage.cpp (and `method` in
//             GhostReSTIRCommon.cpp); README "Pass reference" (ghost-render --list-passes --properties).
// Method baseline (Lin et al. 2021): baseline/BaselineShade.comp, F evaluated with the exact transmittance T at
// full resolution, times W = wSum / (p_hat M).
// Metrics: nonFiniteEstimates, storedTargetMismatches (p_hat != luminance(F) as stored), and with verifyTarget
//          verifiedSamples, targetMismatches (replayed p_hat differs from the stored one by more than 1e-3),
//          verifiedReconnections, jacobianMismatches, verifiedOwnDomain, segmentMismatches (the identity shift did
//          not find the base segment's n nulls and tau_n | tau_{n+1} again), roundTripsTried, roundTrips,
//          roundTripsOtherNulls (n' != n), roundTripFailures, maxReciprocityError (max |J J' - 1|), truncatedVerify,
//          suffixChecks (samples with a cached suffix whose shift to the round trip's pixel was also traced past
//          x_k), suffixMismatches (the two disagree: one failed, or target or J differ by more than 1e-3 relative),
//          maxSuffixError (their largest relative target difference).
//          Baseline: nonFiniteEstimates, truncatedWalks and cut*.
#pragma once

#include "GhostReSTIRCommon.h"

namespace ghost::passes {

class GhostReSTIRShade : public restir::GhostPass {
public:
    GhostReSTIRShade(gpu::DevicePtr device, const Properties& props);
    std::string type() const override { return "GhostReSTIR-Shade"; }
    graph::RenderPassReflection reflect(const graph::CompileData& data) const override;
    void execute(graph::RenderContext& ctx, const graph::RenderData& data) override;

private:
    std::string status() const override;

    gpu::TexturePtr mNoEstimate;  // 1x1, alpha 0: bound when `estimate` is not connected
};

}  // namespace ghost::passes
