// TestPatternRenderer: an EditorRenderer that draws TestPattern.comp (spheres over a ground plane through the
// editor camera, animated), one compute dispatch into an RGBA8 display texture. Two palettes make two
// "graphs" ("test-pattern" warm/checker, "test-pattern-cool" cool/rings) so the selector and --switch-graph
// can be exercised before real render graphs exist. The pipeline compiles on first use (lazily, like a graph).
#pragma once

#include "editor/EditorRenderer.h"
#include "gpu/Gpu.h"

namespace ghost::editor {

class TestPatternRenderer : public EditorRenderer {
public:
    TestPatternRenderer(gpu::DevicePtr device, std::string name, int palette);

    std::string name() const override { return mName; }
    std::string description() const override;
    void activate() override;
    void resize(uint32_t width, uint32_t height) override;
    std::shared_ptr<gpu::Texture> render(gpu::CommandList& cmd, const FrameContext& ctx) override;
    void renderUI(Ui& ui) override;

private:
    gpu::DevicePtr mDevice;
    std::string mName;
    int mPalette;
    bool mAnimate = true;
    float mTimeScale = 1.f;
    gpu::ComputePipelinePtr mPipeline;
    gpu::TexturePtr mOutput;
};

}  // namespace ghost::editor
