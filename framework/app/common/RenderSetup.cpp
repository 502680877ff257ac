#include "app/common/RenderSetup.h"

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

std::map<std::string, double> planMetrics(graph::ExecutionPlan& plan) {
    std::map<std::string, double> metrics;
    for (const auto& pp : plan.passes())
        for (const auto& [key, value] : pp.pass->metrics()) metrics[pp.name + "." + key] = value;
    return metrics;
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

}  // namespace ghost::app
