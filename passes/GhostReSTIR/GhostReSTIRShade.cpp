#include "GhostReSTIRShade.h"

#include "scene/Scene.h"
#include "scene/SceneGpu.h"

namespace ghost::passes {

namespace {
const char* kReservoirs = "reservoirs";
const char* kColor = "color";
const char* kDebug[4] = {"debugM", "debugW", "debugPathLength", "debugShiftFailed"};
const char* kDebugVars[4] = {"gDebugM", "gDebugW", "gDebugPathLength", "gDebugShiftFailed"};
}  // namespace

GhostReSTIRShade::GhostReSTIRShade(gpu::DevicePtr device, const Properties& props)
    : GhostPass(std::move(device), "GhostReSTIR-Shade", 2 + kCutReasons),
      mChecks(mDevice, 2, "GhostReSTIR-Shade.checks") {
    mProperties.add("verifyTarget", mVerify, "replay every sample and compare its target with the stored one");
    mBaseline.declare(mProperties, false);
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
    for (int i = 0; i < 4; ++i) vars[kDebugVars[i]] = data.texture(kDebug[i]);
    vars["Stats"] = mStats.buffer();
    dispatchOverOutput(ctx, data, vars);
    mStats.record(*ctx.cmd, ctx.globalFrame);
    if (mVerify && !baseline) {
        if (!mVerifyKernel) mVerifyKernel = restir::createGhostKernel(mDevice, "Verify.comp");
        gpu::ShaderVars v(mVerifyKernel);
        sceneGpu.bind(v);
        v["Reservoirs"] = data.buffer(kReservoirs);
        v["Checks"] = mChecks.buffer();
        dispatchOverOutput(ctx, data, v);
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
        m["verifiedSamples"] = double(c[0]);
        m["targetMismatches"] = double(c[1]);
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
