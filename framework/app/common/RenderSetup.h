// RenderSetup: what the headless programs (ghost-render, ghost-compare) share to render a graph on a scene: a
// graph loaded with --spp and --set applied, a scene loaded and uploaded for repeatable renders, the scene
// advanced frame by frame (a cut resets history), the pass metrics of the last frame, the run's profile
// metadata and PNG previews of outputs.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/SceneCut.h"
#include "core/Cli.h"
#include "core/Image.h"
#include "core/Profiler.h"
#include "core/PropertyOverride.h"
#include "graph/GraphRunner.h"
#include "graph/RenderGraph.h"
#include "scene/Scene.h"

namespace ghost::app {

// Sets the "spp" property of every pass whose properties have one; returns how many (warns when none).
int applySpp(graph::RenderGraph& graph, uint32_t spp);
// Loads a graph file, then --spp (when non-zero), then the overrides in order (the specific one wins).
graph::RenderGraph loadConfiguredGraph(const std::filesystem::path& file, uint32_t spp,
                                       const std::vector<PropertyOverride>& overrides);

// Loads a scene for headless renders (volume sequences wait for each frame, grids respect the device's storage
// buffer limit), sets the camera to `res` (the scene's render.resolution when null), uploads it.
std::unique_ptr<Scene> loadSceneOnDevice(const gpu::DevicePtr& device, const std::filesystem::path& file,
                                         const Resolution* res);
Resolution sceneResolution(const Scene& scene);

// Moves a scene to one frame's time before the frame renders; a volume sequence looping back is a cut, which
// resets the runner's history (and with it accumulation).
class SceneAnimator {
public:
    void advance(Scene& scene, graph::GraphRunner& runner, double time, uint32_t frame);

private:
    SceneCutDetector mCuts;
};

// The scene time frame `frame` renders: `fixedTime` when set (ghost-render --time), else frame / fps.
double frameTime(uint32_t frame, double fps, const std::optional<double>& fixedTime);

// Every pass's metrics of the last frame, as "Pass.metric" (waits for the GPU).
std::map<std::string, double> planMetrics(graph::ExecutionPlan& plan);
// One warning per metric "Pass.truncated<What>" that is not zero: how many of the pass's paths (or pixels,
// replays) a safety limit or the driver's loop limit cut short, which limits, and what that does to the image.
// Such paths end early, so the image is biased (too dark) and a user must be told (ghost-render and
// ghost-compare print these to stderr).
std::vector<std::string> truncationWarnings(const std::map<std::string, double>& metrics);
// The GPU time of every pass in a plan, by pass name, one value per captured frame.
std::map<std::string, std::vector<double>> passGpuTimes(const Profiler& profiler, graph::ExecutionPlan& plan);

// Profile metadata every capture carries: the device, its driver, the commit.
void setDeviceMetadata(Profiler& profiler, const gpu::Device& device, const std::string& commit);
// A headless run's profile set-up: frames left out (`warmup`, else 2 when more than 4 frames), the graph, its
// file, the scene file, resolution and seed, and the device metadata.
struct RunDescription {
    const graph::RenderGraph* graph = nullptr;
    std::string graphFile, sceneFile, commit;
    Resolution res;
    uint32_t seed = 0;
};
void setRunMetadata(Profiler& profiler, const RunDescription& run, const gpu::Device& device);
uint32_t defaultWarmupFrames(uint32_t frames);

// Whether a marked output is display-referred (the ToneMapper's 8-bit output) rather than linear radiance.
bool isDisplayOutput(graph::ExecutionPlan& plan, const std::string& output);
// A PNG of an output: display-referred values as they are, linear ones through the sRGB transfer function.
void writePreview(const std::filesystem::path& path, const Image& image, bool displayReferred);
// What ghost-render writes after the last frame: every marked output as DIR/<Pass>.<field>.exr and a PNG preview of
// the first (the display output). Creates DIR; returns the files written, in order.
std::vector<std::filesystem::path> writeOutputs(graph::GraphRunner& runner, const std::filesystem::path& dir);

}  // namespace ghost::app
