#include "GhostReSTIRInitial.h"

#include <algorithm>

#include "baseline/BaselineInitial.h"
#include "ghost/GhostInitial.h"

namespace ghost::passes {

using namespace restir;

GhostReSTIRInitial::GhostReSTIRInitial(gpu::DevicePtr device, const Properties& props)
    : GhostPass(std::move(device), "GhostReSTIR-Initial", std::max(kInitialStatsCount, kBaselineInitialStatsCount)) {
    mPath.declare(mProperties, &mScene);
    makeMethods<GhostInitial, BaselineInitial>(props, mPath);
}

graph::RenderPassReflection GhostReSTIRInitial::reflect(const graph::CompileData&) const {
    graph::RenderPassReflection r;
    r.addOutput(field::kReservoirs,
                "one reservoir per pixel (GhostReservoir or BaselineReservoir): this frame's candidate")
        .buffer(active().reservoirBytes());
    active().reflect(r);
    return r;
}

void GhostReSTIRInitial::execute(graph::RenderContext& ctx, const graph::RenderData& data) {
    SceneGpu& scene = beginFrame(ctx);
    dispatchAll(ctx, data, scene,
                [&](gpu::ShaderVars& vars, uint32_t) { vars["Reservoirs"] = data.buffer(field::kReservoirs); });
    recordStats(ctx);
}

}  // namespace ghost::passes
