// ScriptRenderer: ghost.Renderer, one graph rendered on one scene as ghost-render renders it: the same scene set-up
// (app::loadSceneOnDevice), frame times (app::frameTime), scene animation and cuts (app::SceneAnimator), runner,
// seed and profile, so a script's frames are bit for bit those of ghost-render with the same seed. It keeps its
// state between calls: render() continues the frame sequence, reset() starts it again, set() is --set.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ScriptScene.h"
#include "app/common/RenderSetup.h"
#include "core/Profiler.h"
#include "graph/GraphRunner.h"
#include "graph/RenderGraph.h"

namespace ghost::script {

struct RendererSettings {
    std::optional<Resolution> res;  // unset: the scene's render.resolution, else 256x256 (ghost-render's default)
    uint32_t seed = 0;
    double fps = 24;
    uint32_t warmup = 0;  // frames left out of profile()
};

class ScriptRenderer {
public:
    // Copies `graph` (the script's Graph stays as it is); compiles it, so a bad graph or property fails here.
    ScriptRenderer(gpu::DevicePtr device, std::shared_ptr<ScriptScene> scene, const graph::RenderGraph& graph,
                   const RendererSettings& settings);
    ~ScriptRenderer();

    // ghost-render's --set PASS.PROPERTY=VALUE: the same parsing and messages; the pass is rebuilt at once, so a
    // value it refuses fails here and leaves the property as it was. Like reset(), the next frame is frame 0.
    void set(const std::string& key, const nlohmann::json& value);
    nlohmann::json get(const std::string& key);

    // Renders `frames` more frames. `interrupted` is asked before each frame (a script's Ctrl-C): when it says
    // true the render stops there, waits for the GPU and returns the frames done. `progress` prints ghost-render's
    // progress lines to stderr.
    uint32_t render(uint32_t frames, bool progress, const std::function<bool()>& interrupted);
    // The next frame starts over: frame 0, history and accumulation reset (the timings stay in profile()).
    void reset();

    Image output(const std::string& name);
    std::vector<std::string> outputs();
    std::map<std::string, double> metrics();
    std::vector<std::string> warnings();  // app::truncationWarnings of metrics()
    // The profile capture (Falcor's layout, as ghost-render --profile writes it) and "passes": per pass its
    // "gpu_time" and "cpu_time" events (records in ms per frame, stats).
    nlohmann::json profile();
    std::vector<std::filesystem::path> saveOutputs(const std::filesystem::path& dir);

    uint64_t frame() const { return mFrame; }
    Resolution resolution() const { return mRes; }
    double lastFrameTime() const { return mLastTime; }
    graph::RenderGraph& graph() { return mGraph; }

private:
    void requireFrame(const char* what) const;
    gpu::DevicePtr mDevice;
    std::shared_ptr<ScriptScene> mScriptScene;
    Scene* mScene = nullptr;
    graph::RenderGraph mGraph;
    Profiler mProfiler;
    std::unique_ptr<graph::GraphRunner> mRunner;
    app::SceneAnimator mAnimator;
    Resolution mRes{256, 256};
    double mFps = 24;
    uint64_t mFrame = 0;       // frames since construction or reset()
    uint64_t mRendered = 0;    // frames in all
    uint64_t mCameraVersion = 0;
    double mLastTime = 0;
};

}  // namespace ghost::script
