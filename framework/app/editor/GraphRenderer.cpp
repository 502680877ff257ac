#include "editor/GraphRenderer.h"

#include <functional>

#include "core/Error.h"
#include "core/File.h"
#include "core/Log.h"
#include "graph/GraphCompiler.h"
#include "graph/GraphFile.h"

namespace ghost::editor {

namespace fs = std::filesystem;

GraphRenderer::GraphRenderer(gpu::DevicePtr device, graph::RenderGraph graph, Scene* scene)
    : mDevice(std::move(device)), mGraph(std::move(graph)), mScene(scene),
      mWatcher({fs::path(GHOST_SOURCE_DIR) / "shaders", fs::path(GHOST_SOURCE_DIR) / "passes"}, {".comp", ".glsl", ".h"}) {
    mEncode = gpu::ComputePipeline::create(mDevice, {fs::path(GHOST_SOURCE_DIR) / "framework/app/editor/DisplayEncode.comp"});
    mSampler = mDevice->createSampler({gpu::Filter::Nearest});
}

void GraphRenderer::activate() {
    if (mRunner) mRunner->resetHistory();
}

void GraphRenderer::resize(uint32_t width, uint32_t height) {
    mWidth = width;
    mHeight = height;
    if (mRunner) mRunner->setResolution(width, height);
}

std::vector<std::string> GraphRenderer::outputChoices() const {
    std::vector<std::string> names;
    auto* plan = mRunner ? mRunner->plan() : nullptr;
    if (!plan) return names;
    names = plan->outputs();
    for (const auto& pp : plan->passes())
        for (const auto& f : pp.reflection.fields())
            if (f.kind() == graph::ResourceKind::Texture2D) {
                std::string n = pp.name + "." + f.name();
                if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
            }
    return names;
}

gpu::TexturePtr GraphRenderer::selectedTexture() const {
    auto* plan = mRunner->plan();
    if (!plan || plan->outputs().empty()) return nullptr;
    if (!mOutput.empty()) {
        for (const auto& o : plan->outputs())
            if (o == mOutput) return plan->outputTexture(o);
        if (auto t = plan->fieldTexture(mOutput)) return t;
    }
    return plan->outputTexture(plan->outputs().front());
}

void GraphRenderer::encode(gpu::CommandList& cmd, const gpu::TexturePtr& source) {
    if (!mDisplay || mDisplay->width() != source->width() || mDisplay->height() != source->height()) {
        gpu::TextureDesc td;
        td.width = source->width();
        td.height = source->height();
        td.format = gpu::Format::RGBA8Unorm;
        td.name = mGraph.name() + ".display";
        mDisplay = mDevice->createTexture(td);
    }
    gpu::ShaderVars vars(mEncode);
    vars["gInput"] = source;
    vars["gInput"] = mSampler;
    vars["gOutput"] = mDisplay;
    uint32_t size[2] = {source->width(), source->height()};
    vars["pc"]["size"] = size;
    vars["pc"]["exposure"] = mExposure;
    vars["pc"]["displayReferred"] = source->format() == gpu::Format::RGBA8Unorm ? 1u : 0u;
    vars["pc"]["channels"] = gpu::formatChannels(source->format());
    cmd.dispatchThreads(vars, source->width(), source->height());
}

std::shared_ptr<gpu::Texture> GraphRenderer::render(gpu::CommandList& cmd, const FrameContext& ctx) {
    if (!mRunner) {
        mRunner = std::make_unique<graph::GraphRunner>(mDevice, mGraph, ctx.profiler);
        mRunner->setScene(mScene);
        mRunner->setResolution(mWidth ? mWidth : 64, mHeight ? mHeight : 64);
    }
    if (mWatcher.changed()) {
        log::info("shader edit: ", mWatcher.lastChanges().front().string(), mWatcher.lastChanges().size() > 1 ? " and others" : "");
        mReloadRequested = true;
    }
    if (mReloadRequested) {
        mReloadRequested = false;
        mDevice->waitIdle();  // the old pass instances' pipelines may still be in flight
        mError = graph::reloadPasses(mGraph, mDevice);
        if (!mError.empty()) log::error(mGraph.label(), ": reload kept the last good programs:\n", mError);
        else log::info(mGraph.label(), ": shaders reloaded");
    }
    switch (historyChange(ctx)) {
        case HistoryChange::Reset: mRunner->resetHistory(); break;
        case HistoryChange::RestartAccumulation: mRunner->restartAccumulation(); break;
        case HistoryChange::None: break;
    }
    mRunner->setTime(ctx.timeSeconds);
    try {
        mRunner->recordFrame(cmd);
    } catch (const Error& e) {
        // A graph that does not compile (an edit made it invalid): show why, keep showing the last image.
        if (mError != e.what()) log::error(e.what());
        mError = e.what();
        if (!mDisplay) {
            gpu::TextureDesc td;
            td.width = td.height = 8;
            td.format = gpu::Format::RGBA8Unorm;
            mDisplay = mDevice->createTexture(td);
            cmd.clearTexture(*mDisplay, {0.4f, 0.f, 0.f, 1.f});
        }
        return mDisplay;
    }
    if (auto source = selectedTexture()) encode(cmd, source);
    return mDisplay;
}

void GraphRenderer::renderUI(Ui& ui) {
    if (!mGraph.description().empty()) ui.text(mGraph.description());
    auto choices = outputChoices();
    std::string current = mOutput.empty() && !choices.empty() ? choices.front() : mOutput;
    if (!choices.empty() && ui.combo("output", current, choices)) mOutput = current;
    ui.sliderFloat("exposure (stops)", mExposure, -8.f, 8.f);
    if (ui.button("Reload shaders (F5)")) mReloadRequested = true;
    // A save that fails (an unwritable folder) is shown here; the session goes on.
    auto save = [&](const std::function<void()>& f, const std::string& done) {
        try {
            f();
            mSaveMessage = done;
        } catch (const Error& e) {
            mSaveMessage = std::string("save failed: ") + e.what();
            log::error(mSaveMessage);
        }
    };
    if (ui.button("Save graph") && !mGraph.sourceFile().empty())
        save([&] { saveGraph(mGraph.sourceFile()); }, "saved " + mGraph.sourceFile());
    if (ui.button("Save outputs (EXR)")) save([&] { saveOutputs("."); }, "saved the outputs as EXR in .");
    if (!mSaveMessage.empty()) ui.text(mSaveMessage);
    if (!mError.empty()) ui.errorText(mError);
    auto* plan = mRunner ? mRunner->plan() : nullptr;
    if (!plan) return;
    bool changed = false;
    for (const auto& pp : plan->passes()) {
        ui.heading(pp.name + " (" + pp.type + ")");
        changed |= pp.pass->renderUI(ui);
    }
    if (!plan->historyEdges().empty()) {
        ui.heading("History edges");
        for (const auto& h : plan->historyEdges()) ui.text(h.from + " -> " + h.to + " (last frame's copy)");
    }
    if (changed) mGraph.touch();  // recompile at the next frame; history and accumulation restart
}

void GraphRenderer::saveGraph(const std::string& path) {
    graph::saveGraph(mGraph, path);
    log::info(mGraph.label(), ": saved to ", path);
}

void GraphRenderer::saveOutputs(const std::string& dir) {
    if (!mRunner || !mRunner->plan()) fail(mGraph.label(), ": nothing rendered yet, no outputs to save");
    ensureDirectory(dir);
    for (const auto& o : mRunner->plan()->outputs()) {
        fs::path p = fs::path(dir) / (o + ".exr");
        writeExr(p, mRunner->readOutput(o));
        log::info("saved ", p.string());
    }
}

}  // namespace ghost::editor
