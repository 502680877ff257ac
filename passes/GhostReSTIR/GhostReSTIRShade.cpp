#include "GhostReSTIRShade.h"

#include "baseline/BaselineShade.h"
#include "ghost/GhostShade.h"

namespace ghost::passes {

namespace {
const char* kColor = "color";
constexpr int kDebugCount = 5;
const char* kDebug[kDebugCount] = {"debugM", "debugW", "debugPathLength", "debugShiftFailed", "debugReconnection"};
const char* kDebugVars[kDebugCount] = {"gDebugM", "gDebugW", "gDebugPathLength", "gDebugShiftFailed",
                                       "gDebugReconnection"};
}  // namespace

using namespace restir;

// Either method's counters: 2 + one per cut reason.
GhostReSTIRShade::GhostReSTIRShade(gpu::DevicePtr device, const Properties& props)
    : GhostPass(std::move(device), "GhostReSTIR-Shade", 2 + kCutReasons) {
    makeMethods<GhostShade, BaselineShade>(props);
}

graph::RenderPassReflection GhostReSTIRShade::reflect(const graph::CompileData&) const {
    graph::RenderPassReflection r;
    r.addInput(field::kReservoirs, "the final reservoirs").buffer(active().reservoirBytes());
    r.addInput(field::kEstimate,
               "optional: the last resampling's expected estimate (GhostReSTIR-Spatial.estimate), shown where its "
               "alpha is 1 instead of F * W (method ghost)")
        .texture2D()
        .flags(graph::Field::Optional);
    r.addOutput(kColor, "F * W: this frame's estimate").texture2D().format(gpu::Format::RGBA32Float);
    r.addOutput(kDebug[0], "confidence M").texture2D().format(gpu::Format::RGBA32Float);
    r.addOutput(kDebug[1], "contribution weight W").texture2D().format(gpu::Format::RGBA32Float);
    r.addOutput(kDebug[2], "path length of the sample").texture2D().format(gpu::Format::RGBA32Float);
    r.addOutput(kDebug[3], "1 where the temporal shift failed").texture2D().format(gpu::Format::RGBA32Float);
    r.addInternal(field::kVerifyState, "verifyTarget: per pixel between its shift dispatches").buffer(32);
    r.addOutput(kDebug[4], "the sample's reconnection vertex index k (0: replayed whole)")
        .texture2D()
        .format(gpu::Format::RGBA32Float);
    return r;
}

void GhostReSTIRShade::execute(graph::RenderContext& ctx, const graph::RenderData& data) {
    bool restarted = false;
    SceneGpu& scene = beginFrame(ctx, &restarted);
    dispatchAll(ctx, data, scene, [&](gpu::ShaderVars& vars, uint32_t) {
        vars["Reservoirs"] = data.buffer(field::kReservoirs);
        vars["gColor"] = data.texture(kColor);
        for (int i = 0; i < kDebugCount; ++i) vars[kDebugVars[i]] = data.texture(kDebug[i]);
        if (vars.has("gEstimate")) {  // method ghost
            const bool has = data.has(field::kEstimate);
            if (!has && !mNoEstimate) {
                gpu::TextureDesc td;
                td.name = "GhostReSTIR-Shade.noEstimate";
                mNoEstimate = device()->createTexture(td);
                const float zero[4] = {0.f, 0.f, 0.f, 0.f};
                device()->upload(*mNoEstimate, zero, sizeof(zero));
            }
            bindTexture(vars, "gEstimate", has ? data.texture(field::kEstimate) : mNoEstimate);
            vars["pc"]["hasEstimate"] = has ? 1u : 0u;
        }
    });
    recordStats(ctx);
    active().finish(ctx, data, scene, restarted);
}

std::string GhostReSTIRShade::status() const {
    return "non-finite estimates " + std::to_string(counters(false)[0]);
}

}  // namespace ghost::passes
