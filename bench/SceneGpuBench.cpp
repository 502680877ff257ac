// ghost-bench-scene-gpu: per shipped scene, the GPU side of scenes: upload time and size of each asset (NanoVDB
// grids, majorant grids, BVH, mesh, lights, environment) and GPU closest-hit rays per second through the BVH
// (primary rays at 256x256, median of N dispatches after a warm-up). Usage: ghost-bench-scene-gpu [--repeat N]
// [--res N] [--device NAME] [scene.json ...] (default: every scene in scenes/).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "BenchTiming.h"
#include "core/Cli.h"
#include "core/Error.h"
#include "core/Log.h"
#include "gpu/Gpu.h"
#include "scene/Scene.h"
#include "scene/SceneGpu.h"

using namespace ghost;
namespace fs = std::filesystem;

namespace {

using bench::msSince;

void benchScene(const gpu::DevicePtr& device, const fs::path& file, uint32_t repeat, uint32_t res) {
    SceneLoadOptions lo;
    lo.volume.maxGridBytes = device->info().maxStorageBufferRange;
    auto t0 = std::chrono::steady_clock::now();
    auto scene = Scene::load(file, lo);
    const double loadMs = msSince(t0);
    scene->camera().setResolution(res, res);
    scene->camera().update(0.0, 0);
    t0 = std::chrono::steady_clock::now();
    auto gpuScene = SceneGpu::create(device, *scene);
    const double uploadMs = msSince(t0);
    std::printf("%s: load %.1f ms, upload %.1f ms, %.2f MiB\n", file.filename().string().c_str(), loadMs, uploadMs,
                double(gpuScene->totalBytes()) / double(1 << 20));
    for (const auto& u : gpuScene->uploads())
        std::printf("  %-60s %10.3f MiB %9.2f ms  %8.1f MiB/s\n", u.what.c_str(), double(u.bytes) / double(1 << 20), u.ms,
                    u.ms > 0 ? double(u.bytes) / double(1 << 20) / (u.ms / 1000.0) : 0.0);
    if (scene->mesh().triangleCount() == 0) {
        std::printf("  closest hit: no triangles\n");
        return;
    }
    auto kernel = gpu::ComputePipeline::create(
        device, {fs::path(GHOST_SOURCE_DIR) / "bench/shaders/ClosestHitBench.comp", {}, {}, true}, "ClosestHitBench");
    auto out = device->createBuffer({uint64_t(res) * res * 4, gpu::MemoryType::DeviceLocal, "bench.t"});
    const double median = bench::medianSubmitMs(device, repeat, [&](gpu::CommandList& cmd, uint32_t pass) {
        gpu::ShaderVars vars(kernel);
        gpuScene->bind(vars);
        vars["gOut"] = out;
        uint32_t size[2] = {res, res};
        vars["pc"]["size"] = size;
        vars["pc"]["pass"] = pass;
        cmd.dispatchThreads(vars, res, res);
    });
    std::printf("  closest hit: %u triangles, %ux%u primary rays, median %.2f ms: %.2f Mrays/s\n",
                uint32_t(scene->mesh().triangleCount()), res, res, median, double(res) * res / (median * 1e3));
}

}  // namespace

int main(int argc, char** argv) {
    try {
        uint32_t repeat = 5, res = 256;
        std::string deviceName;
        std::vector<std::string> files;
        Cli cli("ghost-bench-scene-gpu", "Scene upload times per asset and GPU closest-hit rays per second.");
        cli.option("--repeat", repeat, "N", "timed dispatches per scene (default 5)")
            .option("--res", res, "N", "primary rays N x N (default 256)")
            .option("--device", deviceName, "NAME", "device whose name contains NAME")
            .option("--scene", files, "FILE", "scene file (repeatable; default: every scene in scenes/)");
        if (!cli.parse(argc, argv)) return 0;
        if (repeat == 0) fail("option --repeat: expected a positive integer");
        if (files.empty()) {
            for (const auto& e : fs::directory_iterator(fs::path(GHOST_SOURCE_DIR) / "scenes"))
                if (e.path().extension() == ".json") files.push_back(e.path().string());
            std::sort(files.begin(), files.end());
        }
        log::setLevel(log::Level::Warning);
        auto device = gpu::Device::create({.nameFilter = deviceName});
        std::printf("device: %s\n", device->info().summary().c_str());
        for (const auto& f : files) benchScene(device, f, repeat, res);
        return 0;
    } catch (const Error& e) {
        std::fprintf(stderr, "ghost-bench-scene-gpu: %s\n", e.what());
        return 1;
    }
}
