#include "GhostShade.h"

#include <array>
#include <cstring>

#include "scene/SceneGpu.h"

namespace ghost::passes::restir {

namespace {
constexpr uint32_t kCheckCount = 14 + kCutReasons;  // Verify.comp
}

GhostShade::GhostShade(GhostPass& node, PropertyList& list)
    : GhostStage(node, "Shade.comp"), mChecks(node.device(), kCheckCount, "GhostReSTIR-Shade.checks") {
    list.add("verifyTarget", mVerify,
             "shift every sample into its own domain and to a pixel verifyOffset away and back; compare targets,"
             " Jacobians and the reconstructed reconnection segment with the stored ones");
    list.add("verifyOffsetX", mVerifyOffsetX, "the round trip's pixel offset in x (wrapped into the image)")
        .range(-64, 64);
    list.add("verifyOffsetY", mVerifyOffsetY, "the round trip's pixel offset in y").range(-64, 64);
}

gpu::ShaderVars GhostShade::vars(graph::RenderContext&, const graph::RenderData&, SceneGpu&, uint32_t) {
    return gpu::ShaderVars(mKernel);
}

void GhostShade::finish(graph::RenderContext& ctx, const graph::RenderData& data, SceneGpu& scene, bool restarted) {
    if (restarted) ctx.cmd->fillBuffer(*mChecks.buffer(), 0);
    if (!mVerify) return;
    const gpu::ComputePipelinePtr verify = replayKernel("Verify.comp", mReplay);
    for (uint32_t phase = 0; phase < 4; ++phase) {  // Verify.comp: one shift per dispatch
        gpu::ShaderVars v(verify);
        scene.bind(v);
        v["Reservoirs"] = data.buffer(field::kReservoirs);
        v["Checks"] = mChecks.buffer();
        v["State"] = data.buffer(field::kVerifyState);
        v["pc"]["offset"].setBytes(std::array<int32_t, 2>{mVerifyOffsetX, mVerifyOffsetY}.data(), 2 * sizeof(int32_t));
        v["pc"]["phase"] = phase;
        mNode.dispatch(ctx, data, v);
    }
    mChecks.record(*ctx.cmd, ctx.globalFrame);
}

std::map<std::string, double> GhostShade::metrics() {
    const auto& v = mNode.counters(true);
    std::map<std::string, double> m = {{"nonFiniteEstimates", double(v[0])}, {"storedTargetMismatches", double(v[1])}};
    if (!mVerify) return m;
    const auto& c = mChecks.read().values;
    float maxError = 0.0f;
    std::memcpy(&maxError, &c[9], sizeof(float));
    m["verifiedSamples"] = double(c[0]);
    m["targetMismatches"] = double(c[1]);
    m["verifiedReconnections"] = double(c[2]);
    m["jacobianMismatches"] = double(c[3]);
    m["verifiedOwnDomain"] = double(c[4]);
    m["segmentMismatches"] = double(c[5]);
    m["roundTrips"] = double(c[6]);
    m["roundTripsOtherNulls"] = double(c[7]);
    m["roundTripFailures"] = double(c[8]);
    m["maxReciprocityError"] = double(maxError);
    m["roundTripsTried"] = double(c[10]);
    addCutMetrics(m, "Verify", &c[11]);
    float maxSuffix = 0.0f;
    std::memcpy(&maxSuffix, &c[13 + kCutReasons], sizeof(float));
    m["suffixChecks"] = double(c[11 + kCutReasons]);
    m["suffixMismatches"] = double(c[12 + kCutReasons]);
    m["maxSuffixError"] = double(maxSuffix);
    return m;
}

}  // namespace ghost::passes::restir
