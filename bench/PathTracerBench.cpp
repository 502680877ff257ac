// ghost-bench-pathtracer: the Null-Scattering path tracer's cost per shipped scene: ms per frame, paths per second
// and tentative collisions per path at 256x256 (1 path per pixel per frame), after 2 warm-up frames; then the
// ratio of the same procedural cloud at 512^3 and 128^3 voxels with delta tracking (null scattering: the cost
// should stay nearly flat) and with regular tracking (a voxel DDA: the cost should grow with resolution).
// Not run by CI. Usage: ghost-bench-pathtracer [--frames N] [--res WxH] [--spp N] [--only NAME]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "PassLibrary.h"
#include "core/Error.h"
#include "graph/GraphRunner.h"
#include "scene/Scene.h"
#include "scene/SceneGpu.h"

using namespace ghost;
namespace fs = std::filesystem;

namespace {

struct Result {
    double msPerFrame = 0, pathsPerSecond = 0, collisionsPerPath = 0;
};

Result benchScene(const gpu::DevicePtr& device, const fs::path& file, uint32_t w, uint32_t h, uint32_t spp, int frames,
                  const std::string& tracking = "delta") {
    SceneLoadOptions lo;
    lo.volume.waitForFrames = true;
    lo.volume.maxGridBytes = device->info().maxStorageBufferRange;
    auto scene = Scene::load(file, lo);
    scene->camera().setResolution(w, h);
    SceneGpu::attach(device, *scene);
    graph::RenderGraph g("bench_pathtracer");
    Properties p;
    p.set("spp", spp);
    p.set("tracking", tracking);
    g.addPass("PT", "PathTracer", p);
    g.markOutput("PT.color");
    graph::GraphRunner runner(device, g);
    runner.setResolution(w, h);
    runner.setScene(scene.get());
    auto frame = [&](int f) {
        scene->gpu()->update(scene->update(double(f) / 24.0, uint32_t(f)));
        runner.renderFrame();
    };
    for (int f = 0; f < 2; ++f) frame(f);  // warm-up: pipeline creation, first uploads
    runner.finish();
    const double before = g.passInstance("PT")->metrics()["paths"];
    const auto t0 = std::chrono::steady_clock::now();
    for (int f = 2; f < 2 + frames; ++f) frame(f);
    runner.finish();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    auto m = g.passInstance("PT")->metrics();
    Result r;
    r.msPerFrame = 1000.0 * seconds / frames;
    r.pathsPerSecond = (m["paths"] - before) / seconds;
    r.collisionsPerPath = m["collisionsPerPath"];
    return r;
}

}  // namespace

int main(int argc, char** argv) {
    int frames = 8;
    uint32_t w = 256, h = 256, spp = 1;
    std::string only;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        auto next = [&]() -> std::string {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "ghost-bench-pathtracer: %s needs a value\n", a.c_str());
                std::exit(2);
            }
            return argv[++i];
        };
        if (a == "--frames") frames = std::atoi(next().c_str());
        else if (a == "--spp") spp = uint32_t(std::atoi(next().c_str()));
        else if (a == "--only") only = next();
        else if (a == "--res") {
            std::string v = next();
            if (std::sscanf(v.c_str(), "%ux%u", &w, &h) != 2) {
                std::fprintf(stderr, "ghost-bench-pathtracer: --res: expected WxH, got '%s'\n", v.c_str());
                return 2;
            }
        } else {
            std::fprintf(stderr, "usage: ghost-bench-pathtracer [--frames N] [--res WxH] [--spp N] [--only NAME]\n");
            return 2;
        }
    }
    if (frames < 1 || spp < 1) {
        std::fprintf(stderr, "ghost-bench-pathtracer: --frames and --spp must be positive\n");
        return 2;
    }
    try {
        gpu::DevicePtr device = gpu::Device::create({});
        passes::registerBuiltinPasses();
        std::printf("device: %s; %ux%u, %u path(s) per pixel per frame, %d frames after 2 warm-up frames\n\n",
                    device->info().name.c_str(), w, h, spp, frames);
        std::printf("| scene | ms/frame | Mpaths/s | tentative collisions/path |\n|---|---|---|---|\n");
        std::vector<fs::path> files;
        for (const auto& e : fs::directory_iterator(fs::path(GHOST_SOURCE_DIR) / "scenes"))
            if (e.path().extension() == ".json" && (only.empty() || e.path().stem() == only)) files.push_back(e.path());
        std::sort(files.begin(), files.end());
        std::map<std::string, Result> results;
        for (const fs::path& f : files) {
            try {
                Result r = benchScene(device, f, w, h, spp, frames);
                results[f.stem().string()] = r;
                std::printf("| %s | %.1f | %.3f | %.1f |\n", f.stem().string().c_str(), r.msPerFrame, r.pathsPerSecond / 1e6,
                            r.collisionsPerPath);
            } catch (const Error& e) {
                std::printf("| %s | failed: %s | | |\n", f.stem().string().c_str(), e.what());
            }
            std::fflush(stdout);
        }
        if (results.count("cloud_128") && results.count("cloud_512")) {
            const fs::path dir = fs::path(GHOST_SOURCE_DIR) / "scenes";
            Result r128 = benchScene(device, dir / "cloud_128.json", w, h, spp, frames, "regular");
            Result r512 = benchScene(device, dir / "cloud_512.json", w, h, spp, frames, "regular");
            std::printf("\n| cloud (same cloud, 64x the voxels) | 128^3 ms/frame | 512^3 ms/frame | 512 / 128 |\n|---|---|---|---|\n");
            std::printf("| delta tracking (null scattering) | %.1f | %.1f | %.2fx |\n", results["cloud_128"].msPerFrame,
                        results["cloud_512"].msPerFrame, results["cloud_512"].msPerFrame / results["cloud_128"].msPerFrame);
            std::printf("| regular tracking (voxel DDA) | %.1f | %.1f | %.2fx |\n", r128.msPerFrame, r512.msPerFrame,
                        r512.msPerFrame / r128.msPerFrame);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "ghost-bench-pathtracer: %s\n", e.what());
        return 1;
    }
    return 0;
}
