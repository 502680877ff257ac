#include "app/common/RenderSetup.h"

#include <cctype>
#include <cstdio>

#include "core/File.h"
#include "core/Log.h"
#include "graph/GraphFile.h"
#include "scene/SceneGpu.h"

namespace ghost::app {

int applySpp(graph::RenderGraph& graph, uint32_t spp) {
    int applied = 0;
    for (auto& node : graph.passes()) {
        Properties p = graph.currentProperties(node);
        if (!p.has("spp")) continue;
        p.set("spp", spp);
        graph.setPassProperties(node.name, p);
        ++applied;
    }
    if (!applied) log::warn("--spp ", spp, ": no pass in ", graph.label(), " has an 'spp' property; ignored");
    return applied;
}

graph::RenderGraph loadConfiguredGraph(const std::filesystem::path& file, uint32_t spp,
                                       const std::vector<PropertyOverride>& overrides) {
    graph::RenderGraph graph = graph::loadGraph(file);
    if (spp) applySpp(graph, spp);
    for (const auto& ov : overrides) graph.overrideProperty(ov);
    return graph;
}

std::unique_ptr<Scene> loadSceneOnDevice(const gpu::DevicePtr& device, const std::filesystem::path& file,
                                         const Resolution* res) {
    SceneLoadOptions lo;
    lo.volume.waitForFrames = true;
    lo.volume.maxGridBytes = device->info().maxStorageBufferRange;
    auto scene = Scene::load(file, lo);
    const Resolution r = res ? *res : sceneResolution(*scene);
    scene->camera().setResolution(r.width, r.height);
    SceneGpu::attach(device, *scene);
    return scene;
}

Resolution sceneResolution(const Scene& scene) {
    return {scene.desc().render.width, scene.desc().render.height};
}

void SceneAnimator::advance(Scene& scene, graph::GraphRunner& runner, double time, uint32_t frame) {
    scene.gpu()->update(scene.update(time, frame));
    runner.setTime(time);
    if (mCuts.update(scene)) runner.resetHistory();
}

double frameTime(uint32_t frame, double fps, const std::optional<double>& fixedTime) {
    return fixedTime ? *fixedTime : double(frame) / fps;
}

std::map<std::string, double> planMetrics(graph::ExecutionPlan& plan) {
    std::map<std::string, double> metrics;
    for (const auto& pp : plan.passes())
        for (const auto& [key, value] : pp.pass->metrics()) metrics[pp.name + "." + key] = value;
    return metrics;
}

std::vector<std::string> truncationWarnings(const std::map<std::string, double>& metrics) {
    static const std::pair<const char*, const char*> kReasons[] = {
        {"cutByDriverLoopLimit", "the driver's loop limit (lavapipe ends a thread's loop after about 65535 iterations)"},
        {"cutTentativeCollisions", "the tentative-collision limit of one segment"},
        {"cutMajorantWalk", "the majorant-cell limit of one flight"},
        {"cutPathSegments", "the segment limit of one path"},
        {"cutRegularSteps", "the voxel-step limit of regular tracking"}};
    std::vector<std::string> warnings;
    for (const auto& [key, value] : metrics) {
        const size_t dot = key.find('.');
        if (dot == std::string::npos || key.compare(dot + 1, 9, "truncated") != 0 || !(value > 0)) continue;
        const std::string pass = key.substr(0, dot);
        std::string what = key.substr(dot + 10);
        for (char& c : what) c = char(std::tolower(static_cast<unsigned char>(c)));
        char line[512];
        auto total = metrics.find(pass + "." + what);
        if (total != metrics.end() && total->second > 0)
            std::snprintf(line, sizeof line, "%s: %.0f of %.0f %s (%.2f%%) were cut short by", pass.c_str(), value,
                          total->second, what.c_str(), 100.0 * value / total->second);
        else
            std::snprintf(line, sizeof line, "%s: %.0f %s were cut short by", pass.c_str(), value, what.c_str());
        std::string w = line;
        bool first = true;
        for (const auto& [reason, text] : kReasons) {
            auto r = metrics.find(pass + "." + reason);
            if (r == metrics.end() || !(r->second > 0)) continue;
            std::snprintf(line, sizeof line, "%s %s (%s %.0f)", first ? "" : ";", text, reason, r->second);
            w += line;
            first = false;
        }
        w += ": they end early, so the image is biased (too dark where they were cut).";
        auto loop = metrics.find(pass + ".cutByDriverLoopLimit");
        if (loop != metrics.end() && loop->second > 0) {
            auto perThread = metrics.find(pass + ".pathsPerThread");
            if (perThread != metrics.end() && perThread->second > 1) {
                std::snprintf(line, sizeof line,
                              " %.0f paths per thread and dispatch take too many loop iterations for this device: set "
                              "%s.pathsPerThread lower (0: automatic, within the limit), or render on a GPU device, "
                              "which has no such limit.",
                              perThread->second, pass.c_str());
                w += line;
            } else {
                w += " The medium takes too many tentative collisions per path for this device (a very large "
                     "densityScale against its majorant grid: each collision costs about 10-50 loop iterations); "
                     "lower densityScale, or render on a GPU device, which has no such limit.";
            }
        }
        warnings.push_back(w);
    }
    return warnings;
}

std::map<std::string, std::vector<double>> passGpuTimes(const Profiler& profiler, graph::ExecutionPlan& plan) {
    std::map<std::string, std::vector<double>> times;
    for (const auto& pp : plan.passes())
        times[pp.name] = profiler.records(graph::ExecutionPlan::eventName(plan.graphName(), pp.name, "gpu_time"));
    return times;
}

void setDeviceMetadata(Profiler& profiler, const gpu::Device& device, const std::string& commit) {
    profiler.setMetadata("device", device.info().name);
    profiler.setMetadata("driver", device.info().driverName + " " + device.info().driverInfo);
    profiler.setMetadata("commit", commit);
}

void setRunMetadata(Profiler& profiler, const RunDescription& run, const gpu::Device& device) {
    profiler.setMetadata("graph", run.graph->name());
    profiler.setMetadata("graph_file", run.graphFile);
    profiler.setMetadata("scene", run.sceneFile);
    profiler.setMetadata("resolution", {run.res.width, run.res.height});
    profiler.setMetadata("seed", run.seed);
    setDeviceMetadata(profiler, device, run.commit);
}

uint32_t defaultWarmupFrames(uint32_t frames) {
    return frames > 4 ? 2 : 0;
}

bool isDisplayOutput(graph::ExecutionPlan& plan, const std::string& output) {
    return plan.outputTexture(output)->format() == gpu::Format::RGBA8Unorm;
}

void writePreview(const std::filesystem::path& path, const Image& image, bool displayReferred) {
    Image p = image;
    if (!displayReferred)
        for (size_t i = 0; i < p.rgba.size(); ++i)
            if (i % 4 != 3) p.rgba[i] = linearToSrgb(p.rgba[i]);
    writePng(path, p);
}

std::vector<std::filesystem::path> writeOutputs(graph::GraphRunner& runner, const std::filesystem::path& dir) {
    ensureDirectory(dir);
    std::vector<std::filesystem::path> written;
    const auto& outputs = runner.plan()->outputs();
    for (size_t i = 0; i < outputs.size(); ++i) {
        Image img = runner.readOutput(outputs[i]);
        written.push_back(dir / (outputs[i] + ".exr"));
        writeExr(written.back(), img);
        if (i == 0) {
            written.push_back(dir / (outputs[i] + ".png"));
            writePreview(written.back(), img, isDisplayOutput(*runner.plan(), outputs[i]));
        }
    }
    return written;
}

}  // namespace ghost::app
