#include "GhostReSTIRShade.h"

#include "scene/Scene.h"
#include "scene/SceneGpu.h"

#include <array>
#include <cstring>

namespace ghost::passes {

namespace {
const char* kReservoirs = "reservoirs";
const char* kColor = "color";
const char* kVerifyState = "verifyState";
constexpr int kDebugCount = 5;
const char* kDebug[kDebugCount] = {"debugM", "debugW", "debugPathLength", "debugShiftFailed", "debugReconnection"};
const char* kDebugVars[kDebugCount] = {"gDebugM", "gDebugW", "gDebugPathLength", "gDebugShiftFailed",
                                       "gDebugReconnection"};
constexpr uint32_t kCheckCount = 14 + kCutReasons;  // Verify.comp
}  // namespace

GhostReSTIRShade::GhostReSTIRShade(gpu::DevicePtr device, const Properties& props)
    : GhostPass(std::move(device), "GhostReSTIR-Shade", 2 + kCutReasons),
      mChecks(mDevice, kCheckCount, "GhostReSTIR-Shade.checks") {
    mProperties.add("verifyTarget", mVerify,
                    "shift every sample into its own domain and to a pixel verifyOffset away and back; compare targets,"
                    " Jacobians and the reconstructed reconnection segment with the stored ones");
    mProperties.add("verifyOffsetX", mVerifyOffsetX, "the round trip's pixel offset in x (wrapped into the image)")
        .range(-64, 64);
    mProperties.add("verifyOffsetY", mVerifyOffsetY, "the round trip's pixel offset in y").range(-64, 64);
    mBaseline.declare(mProperties, false, &mScene);
    mProperties.read(props);
    mKernel = restir::createGhostKernel(mDevice, "Shade.comp");
}

graph::RenderPassReflection GhostReSTIRShade::reflect(const graph::CompileData&) const {
    graph::RenderPassReflection r;
    r.addInput(kReservoirs, "the final reservoirs").buffer(mBaseline.reservoirBytes());
    r.addOutput(kColor, "F * W: this frame's estimate").texture2D().format(gpu::Format::RGBA32Float);
    r.addOutput(kDebug[0], "confidence M").texture2D().format(gpu::Format::RGBA32Float);
    r.addOutput(kDebug[1], "contribution weight W").texture2D().format(gpu::Format::RGBA32Float);
    r.addOutput(kDebug[2], "path length of the sample").texture2D().format(gpu::Format::RGBA32Float);
    r.addOutput(kDebug[3], "1 where the temporal shift failed").texture2D().format(gpu::Format::RGBA32Float);
    r.addInternal(kVerifyState, "verifyTarget: per pixel between its shift dispatches").buffer(32);
    r.addOutput(kDebug[4], "the sample's reconnection vertex index k (0: replayed whole)")
        .texture2D()
        .format(gpu::Format::RGBA32Float);
    return r;
}

void GhostReSTIRShade::execute(graph::RenderContext& ctx, const graph::RenderData& data) {
    bool restarted = false;
    SceneGpu& sceneGpu = beginFrame(ctx, &restarted);
    if (restarted) ctx.cmd->fillBuffer(*mChecks.buffer(), 0);
    const bool baseline = mBaseline.baseline();
    gpu::ShaderVars vars = baseline ? baselineVars(ctx, sceneGpu, "BaselineShade.comp") : gpu::ShaderVars(mKernel);
    vars["Reservoirs"] = data.buffer(kReservoirs);
    vars["gColor"] = data.texture(kColor);
    for (int i = 0; i < kDebugCount; ++i) vars[kDebugVars[i]] = data.texture(kDebug[i]);
    vars["Stats"] = mStats.buffer();
    dispatchOverOutput(ctx, data, vars);
    mStats.record(*ctx.cmd, ctx.globalFrame);
    if (mVerify && !baseline) {
        if (!mVerifyKernel) mVerifyKernel = restir::createGhostKernel(mDevice, "Verify.comp");
        for (uint32_t phase = 0; phase < 4; ++phase) {  // Verify.comp: one shift per dispatch
            gpu::ShaderVars v(mVerifyKernel);
            sceneGpu.bind(v);
            v["Reservoirs"] = data.buffer(kReservoirs);
            v["Checks"] = mChecks.buffer();
            v["State"] = data.buffer(kVerifyState);
            v["pc"]["offset"].setBytes(std::array<int32_t, 2>{mVerifyOffsetX, mVerifyOffsetY}.data(), 2 * sizeof(int32_t));
            v["pc"]["phase"] = phase;
            dispatchOverOutput(ctx, data, v);
        }
        mChecks.record(*ctx.cmd, ctx.globalFrame);
    }
}

std::map<std::string, double> GhostReSTIRShade::metrics() {
    const auto& v = counters(true);
    if (mBaseline.baseline()) {
        std::map<std::string, double> m = {{"nonFiniteEstimates", double(v[0])}, {"truncatedWalks", double(v[1])}};
        addCutMetrics(m, "Pixels", &v[2]);
        return m;
    }
    std::map<std::string, double> m = {{"nonFiniteEstimates", double(v[0])}, {"storedTargetMismatches", double(v[1])}};
    if (mVerify) {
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
    }
    return m;
}

bool GhostReSTIRShade::renderUI(Ui& ui) {
    const bool changed = RenderPass::renderUI(ui);
    const auto& v = counters(false);
    ui.text("non-finite estimates " + std::to_string(v[0]));
    return changed;
}

}  // namespace ghost::passes
