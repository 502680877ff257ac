// GraphRenderer: a render graph file as one entry of the editor's graph selector. It compiles the graph lazily
// (on first selection, after a resize, after a property edit), records it into the editor's frame, and turns the
// selected output (any marked output, or any pass's texture field for debugging) into the display image.
//
// Hot reload: F5, the "Reload shaders" button, or an edit under shaders/ or passes/ (polled twice a second)
// rebuilds the passes, recompiling their kernels; a pass whose kernel fails keeps running its last good program
// and the error (file:line: message) is shown in the Graph panel.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "core/FileWatcher.h"
#include "editor/EditorRenderer.h"
#include "gpu/Gpu.h"
#include "graph/GraphRunner.h"

namespace ghost::editor {

class GraphRenderer : public EditorRenderer {
public:
    GraphRenderer(gpu::DevicePtr device, graph::RenderGraph graph, Scene* scene = nullptr);

    std::string name() const override { return mGraph.name(); }
    std::string description() const override { return mGraph.description(); }
    void activate() override;
    void resize(uint32_t width, uint32_t height) override;
    std::shared_ptr<gpu::Texture> render(gpu::CommandList& cmd, const FrameContext& ctx) override;
    void renderUI(Ui& ui) override;
    void reload() override { mReloadRequested = true; }
    void finish() override {
        if (mRunner) mRunner->finish();
    }
    void saveGraph(const std::string& path) override;
    void saveOutputs(const std::string& dir) override;
    std::string lastError() const override { return mError; }

    // The names the output selector offers: marked outputs first, then every pass's texture field.
    std::vector<std::string> outputChoices() const;

private:
    gpu::TexturePtr selectedTexture() const;
    void encode(gpu::CommandList& cmd, const gpu::TexturePtr& source);

    gpu::DevicePtr mDevice;
    graph::RenderGraph mGraph;
    Scene* mScene;
    std::unique_ptr<graph::GraphRunner> mRunner;
    uint32_t mWidth = 0, mHeight = 0;
    std::string mOutput;  // "" = the display output (first marked output)
    float mExposure = 0.f;
    std::string mError;   // last compile or reload error, shown until the next success
    std::string mSaveMessage;  // what the last Save button did (or why it failed), shown under the buttons
    bool mReloadRequested = false;
    FileWatcher mWatcher;
    gpu::ComputePipelinePtr mEncode;
    gpu::SamplerPtr mSampler;
    gpu::TexturePtr mDisplay;
};

}  // namespace ghost::editor
