// GhostShade: GhostReSTIR-Shade's method ghost (kernels ghost/Shade.comp and, with verifyTarget, ghost/Verify.comp;
// see GhostReSTIRShade.h): F * W of the stored sample, then the optional check that shifts every sample into its
// own domain and to a pixel verifyOffset away and back (four dispatches, one shift each).
#pragma once

#include "GhostStage.h"

namespace ghost::passes::restir {

class GhostShade : public GhostStage {
public:
    GhostShade(GhostPass& node, PropertyList& list);
    gpu::ShaderVars vars(graph::RenderContext& ctx, const graph::RenderData& data, SceneGpu& scene,
                         uint32_t index) override;
    // What verifyTarget's replays are built for (the plan's samples; the kernel itself is built at the first check).
    void compile(const graph::CompileData& cd) override { mReplay = publishedReplaySettings(cd); }
    // verifyTarget's dispatches.
    void finish(graph::RenderContext& ctx, const graph::RenderData& data, SceneGpu& scene, bool restarted) override;
    std::map<std::string, double> metrics() override;

private:
    bool mVerify = false;
    int32_t mVerifyOffsetX = 3, mVerifyOffsetY = 2;
    gpu::GpuReadback<uint32_t> mChecks;
};

}  // namespace ghost::passes::restir
