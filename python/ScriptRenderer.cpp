#include "ScriptRenderer.h"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "GitCommit.h"
#include "core/Error.h"
#include "core/PropertyOverride.h"
#include "graph/GraphFile.h"

namespace ghost::script {

namespace {

// A graph built or loaded by the script, copied through its file form (the layout graph.save writes).
graph::RenderGraph copyGraph(const graph::RenderGraph& g) {
    graph::RenderGraph copy = graph::graphFromJson(graph::graphToJson(g), g.label());
    copy.setSourceFile(g.sourceFile());
    return copy;
}

}  // namespace

ScriptRenderer::ScriptRenderer(gpu::DevicePtr device, std::shared_ptr<ScriptScene> scene,
                               const graph::RenderGraph& graph, const RendererSettings& settings)
    : mDevice(std::move(device)), mScriptScene(std::move(scene)), mGraph(copyGraph(graph)), mFps(settings.fps) {
    if (!(std::isfinite(settings.fps) && settings.fps > 0))
        fail("Renderer: fps: expected a positive number, got ", settings.fps);
    if (settings.res && (settings.res->width == 0 || settings.res->height == 0 || settings.res->width > 16384 ||
                         settings.res->height > 16384))
        fail("Renderer: resolution: expected (width, height) with integers in 1..16384, got (", settings.res->width,
             ", ", settings.res->height, ")");
    if (settings.res) mRes = *settings.res;
    else if (mScriptScene) mRes = mScriptScene->fileResolution();
    if (mScriptScene) {
        mScene = &mScriptScene->onDevice(mDevice, mRes);
        mCameraVersion = mScriptScene->cameraVersion();
    }
    mProfiler.setWarmupFrames(settings.warmup);
    mProfiler.setTraceEnabled(false);
    app::setRunMetadata(mProfiler,
                        {&mGraph, mGraph.sourceFile(), mScriptScene ? mScriptScene->path() : "", GHOST_GIT_COMMIT, mRes,
                         settings.seed},
                        *mDevice);
    mRunner = std::make_unique<graph::GraphRunner>(mDevice, mGraph, &mProfiler);
    mRunner->setResolution(mRes.width, mRes.height);
    if (mScene) mRunner->setScene(mScene);
    mRunner->setSeed(settings.seed);
    mRunner->compile();
}

ScriptRenderer::~ScriptRenderer() = default;

void ScriptRenderer::set(const std::string& key, const nlohmann::json& value) {
    const PropertyOverride ov = parsePropertyOverride(key + "=" + value.dump());
    graph::PassNode* node = mGraph.findPass(ov.pass);
    const Properties before = node ? mGraph.currentProperties(*node) : Properties();
    mGraph.overrideProperty(ov);  // fails listing the passes when there is no such pass
    try {
        mRunner->compile();
    } catch (const Error&) {
        mGraph.setPassProperties(ov.pass, before);
        mGraph.findPass(ov.pass)->overrides.pop_back();
        mRunner->compile();
        throw;
    }
    mFrame = 0;  // the recompiled plan starts its frames over: so does the scene's time
}

nlohmann::json ScriptRenderer::get(const std::string& key) {
    const PropertyOverride ov = parsePropertyOverride(key + "=0", "get");
    const graph::PassNode* node = mGraph.findPass(ov.pass);
    if (!node) fail("get ", key, ": ", mGraph.label(), " has no pass '", ov.pass, "' (passes: ", mGraph.passNames(), ")");
    const Properties p = mGraph.currentProperties(*node);
    if (!p.has(ov.property)) {
        std::string names;
        for (const auto& [k, v] : p.json().items()) names += (names.empty() ? "" : ", ") + k;
        fail("get ", key, ": pass '", ov.pass, "' has no property '", ov.property, "' set (properties: ", names, ")");
    }
    return p.json()[ov.property];
}

uint32_t ScriptRenderer::render(uint32_t frames, bool progress, const std::function<bool()>& interrupted) {
    if (frames == 0) fail("render: frames: expected a positive integer, got 0");
    if (mScriptScene && mScriptScene->cameraVersion() != mCameraVersion) {
        mCameraVersion = mScriptScene->cameraVersion();
        mRunner->resetHistory();  // a new camera is a cut
    }
    if (mScene) mScene->camera().setResolution(mRes.width, mRes.height);  // another renderer may share the scene
    uint32_t done = 0;
    const auto start = std::chrono::steady_clock::now();
    for (; done < frames; ++done) {
        if (interrupted && interrupted()) break;
        const auto t0 = std::chrono::steady_clock::now();
        if (mScene) {
            mLastTime = app::frameTime(uint32_t(mFrame), mFps, mScriptScene->time());
            mAnimator.advance(*mScene, *mRunner, mLastTime, uint32_t(mFrame));
        }
        mRunner->renderFrame();
        ++mFrame;
        ++mRendered;
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        if (progress)
            std::fprintf(stderr, "frame %u/%u  %.1f ms/frame (CPU, GPU runs behind)\n", done + 1, frames, ms);
    }
    mRunner->finish();
    if (progress) {
        const double total = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        std::fprintf(stderr, "done: %u frames in %.1f ms (%.2f ms/frame)%s\n", done, total, done ? total / done : 0.0,
                     done < frames ? " (interrupted)" : "");
    }
    return done;
}

void ScriptRenderer::reset() {
    mRunner->finish();
    mRunner->resetHistory();
    mFrame = 0;
}

void ScriptRenderer::requireFrame(const char* what) const {
    if (mRendered == 0) fail(what, ": no frame rendered yet (call render() first)");
}

Image ScriptRenderer::output(const std::string& name) {
    requireFrame("output");
    return mRunner->readOutput(name);
}

std::vector<std::string> ScriptRenderer::outputs() {
    return mRunner->plan()->outputs();
}

std::map<std::string, double> ScriptRenderer::metrics() {
    requireFrame("metrics");
    return app::planMetrics(*mRunner->plan());
}

std::vector<std::string> ScriptRenderer::warnings() {
    return mRendered ? app::truncationWarnings(metrics()) : std::vector<std::string>{};
}

nlohmann::json ScriptRenderer::profile() {
    mRunner->finish();
    nlohmann::json j = mProfiler.captureJson();
    nlohmann::json passes = nlohmann::json::object();
    for (const auto& pp : mRunner->plan()->passes())
        for (const char* kind : {"gpu_time", "cpu_time"}) {
            const std::string event = graph::ExecutionPlan::eventName(mRunner->plan()->graphName(), pp.name, kind);
            passes[pp.name][kind] = j["events"].contains(event) ? j["events"][event] : nlohmann::json::object();
        }
    j["passes"] = passes;
    return j;
}

std::vector<std::filesystem::path> ScriptRenderer::saveOutputs(const std::filesystem::path& dir) {
    requireFrame("save_outputs");
    if (std::filesystem::exists(dir) && !std::filesystem::is_directory(dir))
        fail("save_outputs: '", dir.string(), "' is a file; expected a directory (or a path to create)");
    return app::writeOutputs(*mRunner, dir);
}

}  // namespace ghost::script
