// ghost-bench-cold-start: time to the first frame of each of the main job's graphs (the default scene at the main
// job's 128x72), cold and warm, measured side by side in one run. Cold: an empty Mesa shader cache
// (MESA_SHADER_CACHE_DIR pointing at a new temporary folder) and an empty SPIR-V and pipeline cache
// (GHOST_SHADER_CACHE likewise); warm: the same graph again on a new device with the caches the cold run filled.
// Each run is split into its phases: device creation, scene load and upload, graph compile (SPIR-V, reflection,
// resources and the driver's vkCreateComputePipelines, the latter reported on its own), and the first frame
// (record, submit, wait: where a driver that compiles at the first dispatch spends its time). A third run, warm
// again, builds the pipelines on one thread (GHOST_PIPELINE_THREADS=1) to show what building them in parallel buys.
// Not run by CI. Usage: ghost-bench-cold-start [--graphs a,b,...] [--res WxH] [--scene FILE] [--keep]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

#include "PassLibrary.h"
#include "core/Cli.h"
#include "core/Error.h"
#include "graph/GraphFile.h"
#include "graph/GraphRunner.h"
#include "scene/Scene.h"
#include "scene/SceneGpu.h"

using namespace ghost;
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

struct Phases {
    double deviceMs = 0, sceneMs = 0, compileMs = 0, pipelinesMs = 0, firstFrameMs = 0, totalMs = 0;
    size_t kernels = 0, newKernels = 0;
};

// One time-to-first-frame on a fresh device, with the caches under `cacheRoot`.
Phases firstFrame(const fs::path& graphFile, const fs::path& sceneFile, Resolution res, const fs::path& cacheRoot) {
    fs::create_directories(cacheRoot / "mesa");  // Mesa does not create missing parents: it disables its cache
    ::setenv("MESA_SHADER_CACHE_DIR", (cacheRoot / "mesa").c_str(), 1);
    ::setenv("GHOST_SHADER_CACHE", (cacheRoot / "ghost").c_str(), 1);
    Phases p;
    const auto t0 = Clock::now();
    auto t = t0;
    gpu::DeviceDesc dd;
    dd.quiet = true;
    auto device = gpu::Device::create(dd);
    p.deviceMs = msSince(t);

    t = Clock::now();
    SceneLoadOptions lo;
    lo.volume.waitForFrames = true;
    lo.volume.maxGridBytes = device->info().maxStorageBufferRange;
    auto scene = Scene::load(sceneFile, lo);
    scene->camera().setResolution(res.width, res.height);
    SceneGpu::attach(device, *scene);
    p.sceneMs = msSince(t);

    t = Clock::now();
    graph::RenderGraph graph = graph::loadGraph(graphFile);
    graph::GraphRunner runner(device, graph);
    runner.setResolution(res.width, res.height);
    runner.setScene(scene.get());
    const auto& plan = runner.compile();
    p.compileMs = msSince(t);
    p.pipelinesMs = plan.mKernelBuild.wallMs;
    p.kernels = plan.mKernelBuild.pipelines;
    p.newKernels = plan.mKernelBuild.newToDevice;

    t = Clock::now();
    scene->gpu()->update(scene->update(0.0, 0));
    runner.renderFrame();
    runner.finish();
    p.firstFrameMs = msSince(t);
    p.totalMs = msSince(t0);
    return p;
}

void printRow(const std::string& graph, const char* kind, const Phases& p) {
    std::printf("| %s | %s | %.0f | %.0f | %.0f | %.0f (%zu of %zu new) | %.0f | **%.0f** |\n", graph.c_str(), kind,
                p.deviceMs, p.sceneMs, p.compileMs, p.pipelinesMs, p.newKernels, p.kernels, p.firstFrameMs, p.totalMs);
    std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
    try {
        std::string graphs = "null_scattering,ghost_restir,baseline,reference";
        std::string sceneFile = (fs::path(GHOST_SOURCE_DIR) / "scenes/default.json").string();
        Resolution res{128, 72};
        bool keep = false;
        Cli cli("ghost-bench-cold-start", "Cold and warm time to the first frame of the main job's graphs.");
        cli.option("--graphs", graphs, "LIST", "graph names in graphs/ or .json files, comma-separated");
        cli.option("--scene", sceneFile, "FILE", "scene file (default: scenes/default.json)");
        cli.option("--res", res, "WxH", "resolution (default: the main job's 128x72)");
        cli.flag("--keep", keep, "keep the temporary cache folders");
        if (!cli.parse(argc, argv)) return 0;
        passes::registerBuiltinPasses();

        const fs::path root = fs::temp_directory_path() / ("ghost_bench_cold_start_" + std::to_string(::getpid()));
        fs::remove_all(root);
        {
            gpu::DeviceDesc dd;
            dd.quiet = true;
            std::printf("device: %s; scene %s at %ux%u; %u CPU threads\n\n", gpu::Device::create(dd)->info().summary().c_str(),
                        sceneFile.c_str(), res.width, res.height, std::max(1u, std::thread::hardware_concurrency()));
        }
        std::printf("| graph | caches | device ms | scene ms | compile ms | of which vkCreateComputePipelines ms | "
                    "first frame ms | total ms |\n|---|---|---|---|---|---|---|---|\n");
        std::stringstream list(graphs);
        std::string name;
        while (std::getline(list, name, ',')) {
            fs::path file = name.find(".json") != std::string::npos ? fs::path(name)
                                                                     : fs::path(GHOST_SOURCE_DIR) / "graphs" / (name + ".json");
            const fs::path caches = root / fs::path(name).stem();
            printRow(name, "cold", firstFrame(file, sceneFile, res, caches));
            printRow(name, "warm", firstFrame(file, sceneFile, res, caches));
            // The kernels' pipelines built one at a time instead of on every core.
            ::setenv("GHOST_PIPELINE_THREADS", "1", 1);
            printRow(name, "warm, 1 build thread", firstFrame(file, sceneFile, res, caches));
            ::unsetenv("GHOST_PIPELINE_THREADS");
        }
        if (!keep) fs::remove_all(root);
        else std::printf("\ncaches kept in %s\n", root.c_str());
        return 0;
    } catch (const Error& e) {
        std::fprintf(stderr, "ghost-bench-cold-start: %s\n", e.what());
        return 1;
    }
}
