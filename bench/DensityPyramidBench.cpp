// ghost-bench-density-pyramid: the Baseline's volume primitives per scene (default: cloud_128 and cloud_512, the
// resolution-scaling pair): the density pyramid's build time (median of N rebuilds after a warm-up that includes
// lavapipe's kernel compile), its memory, and the cost per primary ray of T*, four distance samples, T~
// (level 1 and level 2), the exact T and nearest regular tracking at full resolution (median of N dispatches).
// Usage: ghost-bench-density-pyramid [--repeat N] [--res N] [--levels N] [--max-binding-mib N] [--device NAME]
// [--scene FILE ...]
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
#include "scene/DensityPyramid.h"
#include "scene/Scene.h"
#include "scene/SceneGpu.h"

using namespace ghost;
namespace fs = std::filesystem;

namespace {

using bench::msSince;

void benchScene(const gpu::DevicePtr& device, const fs::path& file, uint32_t repeat, uint32_t res, uint32_t levels,
                uint64_t maxBindingBytes) {
    SceneLoadOptions lo;
    lo.volume.maxGridBytes = device->info().maxStorageBufferRange;
    lo.volume.waitForFrames = true;
    auto scene = Scene::load(file, lo);
    if (scene->volumes().empty()) return;
    scene->camera().setResolution(res, res);
    scene->camera().update(0.0, 0);
    auto gpuScene = SceneGpu::create(device, *scene);
    const NanoGrid* g = scene->volumes()[0].frame().density ? &*scene->volumes()[0].frame().density : nullptr;
    if (!g) return;
    const int3 lo0 = g->indexMin(), hi0 = g->indexMax();
    std::printf("%s: density %dx%dx%d voxels (NanoVDB %.1f MiB)\n", file.filename().string().c_str(), hi0.x - lo0.x + 1,
                hi0.y - lo0.y + 1, hi0.z - lo0.z + 1, double(g->sizeBytes()) / (1 << 20));

    // Rebuilds of one pyramid (its kernels stay compiled, as in a renderer); pass 0 warms up.
    DensityPyramidOptions o;
    o.levels = levels;
    o.maxBindingBytes = maxBindingBytes;
    auto pyramid = std::make_unique<DensityPyramid>(device, *gpuScene, o);
    const double buildMs = bench::medianSubmitMs(device, repeat, [&](gpu::CommandList& cmd, uint32_t pass) {
        pyramid->markDirty();
        pyramid->update(cmd, pass);
    });
    const PyramidVolume& v = pyramid->layout().volumes[0];
    std::printf(
        "  pyramid: levels %u..%zu dense (level 0 %s), %.1f MiB (density + conservative), history %.1f MiB, "
        "build median %.1f ms\n",
        v.denseFrom, v.levels.size() - 1, v.denseFrom == 0 ? "dense" : "in NanoVDB",
        double(pyramid->bytes()) / (1 << 20), double(pyramid->historyBytes()) / (1 << 20), buildMs);

    auto out = device->createBuffer({uint64_t(res) * res * 8, gpu::MemoryType::DeviceLocal, "bench.T"});
    const char* names[] = {"T* (conservative level 1)", "4 distance samples (level 1)", "T~ (level 1, 1 voxel)",
                           "T~ (level 2, 1.5 voxels)",  "T (level 0, exact trilinear)", "regular tracking (level 0)"};
    for (uint32_t mode = 0; mode < 6; ++mode) {
        auto kernel =
            gpu::ComputePipeline::create(device,
                                         {fs::path(GHOST_SOURCE_DIR) / "bench/shaders/ApproxTransmittanceBench.comp",
                                          {{"MODE", std::to_string(mode)}},
                                          {},
                                          true},
                                         "ApproxTransmittanceBench");
        const double ms = bench::medianSubmitMs(device, repeat, [&](gpu::CommandList& cmd, uint32_t) {
            gpu::ShaderVars vars(kernel);
            gpuScene->bind(vars);
            pyramid->bind(vars);
            vars["gOut"] = out;
            uint32_t size[2] = {res, res};
            vars["pc"]["size"] = size;
            cmd.dispatchThreads(vars, res, res);
        });
        std::vector<uint8_t> bytes = device->readback(*out);
        double truncated = 0;
        for (uint32_t i = 0; i < res * res; ++i) truncated += reinterpret_cast<const float*>(bytes.data())[2 * i + 1];
        std::printf("  %-30s median %8.2f ms for %ux%u rays: %8.1f ns/ray%s\n", names[mode], ms, res, res,
                    ms * 1e6 / (double(res) * res), truncated > 0 ? "  (TRUNCATED WALKS)" : "");
    }
}

}  // namespace

int main(int argc, char** argv) {
    try {
        uint32_t repeat = 3, res = 64, levels = 4, maxBindingMiB = 0;
        std::string deviceName;
        std::vector<std::string> files;
        Cli cli("ghost-bench-density-pyramid", "Density pyramid build time and Baseline transmittance cost per ray.");
        cli.option("--repeat", repeat, "N", "timed builds and dispatches (default 3)")
            .option("--res", res, "N", "primary rays N x N (default 64)")
            .option("--levels", levels, "N", "pyramid levels (default 4)")
            .option("--max-binding-mib", maxBindingMiB, "N", "largest pyramid buffer in MiB (default: the device's)")
            .option("--device", deviceName, "NAME", "device whose name contains NAME")
            .option("--scene", files, "FILE", "scene file (repeatable; default cloud_128.json and cloud_512.json)");
        if (!cli.parse(argc, argv)) return 0;
        if (repeat == 0) fail("option --repeat: expected a positive integer");
        if (files.empty())
            for (const char* f : {"cloud_128.json", "cloud_512.json"})
                files.push_back((fs::path(GHOST_SOURCE_DIR) / "scenes" / f).string());
        log::setLevel(log::Level::Warning);
        auto device = gpu::Device::create({.nameFilter = deviceName});
        std::printf("device: %s\n", device->info().summary().c_str());
        for (const auto& f : files) benchScene(device, f, repeat, res, levels, uint64_t(maxBindingMiB) << 20);
        return 0;
    } catch (const Error& e) {
        std::fprintf(stderr, "ghost-bench-density-pyramid: %s\n", e.what());
        return 1;
    }
}
