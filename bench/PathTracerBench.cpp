// ghost-bench-pathtracer: the Null-Scattering path tracer's cost per shipped scene: ms per frame, paths per second
// and tentative collisions per path at 256x256 (1 path per pixel per frame), after 2 warm-up frames; then the
// ratio of the same procedural cloud at 512^3 and 128^3 voxels with delta tracking (null scattering: the cost
// should stay nearly flat) and with regular tracking (a voxel DDA: the cost should grow with resolution).
// With --levers it instead measures the path tracer's speed levers side by side on the named scenes (default:
// the benchmark scenes of bench/cycles and the cloud): the density lookup (trilinear / stochastic), the grid
// buffers indexed or picked by a switch, and the majorant cell size; each variant's ms per frame, process CPU
// ms per frame, the per-pixel variance of one frame's estimate (from the frames themselves) and the efficiency
// 1 / (variance x CPU time), interleaved over --repeats rounds so that machine noise hits every variant alike, and
// each variant's SIMD lane occupancy (a kernel built with GHOST_LANE_STATS counts it with subgroup operations).
// Not run by CI. Usage: ghost-bench-pathtracer [--frames N] [--res WxH] [--spp N] [--only NAME]
//                       ghost-bench-pathtracer --levers [--frames N] [--res WxH] [--repeats N] [--variants 0,2]
//                                              [SCENE.json ...]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <sys/resource.h>

#include "PassLibrary.h"
#include "core/Error.h"
#include "graph/GraphRunner.h"
#include "scene/Scene.h"
#include "scene/SceneGpu.h"

using namespace ghost;
namespace fs = std::filesystem;

namespace {

// CPU time of the whole process (every lavapipe thread), seconds: on a shared machine it moves far less than the
// wall clock when other work takes the cores.
double processCpuSeconds() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

struct Result {
    double msPerFrame = 0, pathsPerSecond = 0, collisionsPerPath = 0;
    double cpuMsPerFrame = 0;  // process CPU time per frame
    // With `sampleVariance`: the mean over pixels of the variance of one frame's luminance estimate, and the image
    // mean of the luminance.
    double variance = 0, mean = 0;
    double laneOccupancy = 0;  // on a device compiling with GHOST_LANE_STATS (PathTracer::Stats::laneWork), else 0
};

Result benchScene(const gpu::DevicePtr& device, const fs::path& file, uint32_t w, uint32_t h, uint32_t spp, int frames,
                  const std::string& tracking = "delta", const Properties& extra = {}, bool sampleVariance = false,
                  uint32_t majorantBrick = 0) {  // 0: the loader's default
    SceneLoadOptions lo;
    if (majorantBrick) lo.volume.majorantBrickSize = majorantBrick;
    lo.volume.waitForFrames = true;
    lo.volume.maxGridBytes = device->info().maxStorageBufferRange;
    auto scene = Scene::load(file, lo);
    scene->camera().setResolution(w, h);
    SceneGpu::attach(device, *scene);
    graph::RenderGraph g("bench_pathtracer");
    Properties p;
    p.set("spp", spp);
    p.set("tracking", tracking);
    for (const auto& [k, v] : extra.json().items()) p.set(k, v);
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
    const double cpu0 = processCpuSeconds();
    std::vector<double> sum, sumSq;
    if (sampleVariance) sum.assign(size_t(w) * h, 0.0), sumSq.assign(size_t(w) * h, 0.0);
    for (int f = 2; f < 2 + frames; ++f) {
        frame(f);
        if (!sampleVariance) continue;
        Image img = runner.readOutput("PT.color");  // waits for the frame: every variant pays it alike
        for (size_t i = 0; i < sum.size(); ++i) {
            const float* c = &img.rgba[4 * i];
            const double y = 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
            sum[i] += y, sumSq[i] += y * y;
        }
    }
    runner.finish();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpuSeconds = processCpuSeconds() - cpu0;
    auto m = g.passInstance("PT")->metrics();
    Result r;
    r.msPerFrame = 1000.0 * seconds / frames;
    r.cpuMsPerFrame = 1000.0 * cpuSeconds / frames;
    r.pathsPerSecond = (m["paths"] - before) / seconds;
    r.collisionsPerPath = m["collisionsPerPath"];
    if (m.count("laneOccupancy")) r.laneOccupancy = m["laneOccupancy"];
    if (sampleVariance && frames > 1) {
        double var = 0, mean = 0;
        for (size_t i = 0; i < sum.size(); ++i) {
            const double mu = sum[i] / frames;
            var += (sumSq[i] - frames * mu * mu) / (frames - 1);
            mean += mu;
        }
        r.variance = var / double(sum.size()), r.mean = mean / double(sum.size());
    }
    return r;
}

// The levers, side by side: each a set of PathTracer properties; rounds interleave them.
int benchLevers(const gpu::DevicePtr& device, std::vector<fs::path> files, uint32_t w, uint32_t h, int frames,
                int repeats, const std::vector<int>& variants) {
    struct Lever {
        std::string name;
        std::string lookup;
        uint32_t majorantBrick = 8;  // voxels per majorant cell along each axis
        bool switchGrids = false;    // grid buffers picked by a switch (GHOST_NO_DYNAMIC_INDEXING) instead of indexed
        uint32_t spp = 1;            // paths per pixel per frame
        uint32_t pathsPerThread = 1; // PathTracer pathsPerThread (path regeneration over that many paths)
        std::string sampler = "independent";
    };
    const std::vector<Lever> all = {{"before: trilinear, switch, majorant 8^3", "trilinear", 8, true},
                                    {"trilinear, indexed grids, majorant 8^3", "trilinear", 8, false},
                                    {"stochastic, indexed grids, majorant 8^3", "stochastic", 8, false},
                                    {"now: stochastic, indexed grids, majorant 4^3", "stochastic", 4, false},
                                    {"stochastic, indexed grids, majorant 2^3", "stochastic", 2, false},
                                    {"stochastic, indexed grids, majorant 16^3", "stochastic", 16, false},
                                    {"stochastic, switch, majorant 4^3", "stochastic", 4, true},
                                    {"now, 8 paths per frame, 1 per thread", "stochastic", 4, false, 8, 1},
                                    {"now, 8 paths per frame, 8 per thread (regeneration)", "stochastic", 4, false, 8, 8},
                                    {"now, 16 paths per frame, 16 per thread (regeneration)", "stochastic", 4, false, 16, 16},
                                    {"now, 8 paths per frame, 8 per thread, sampler sobol", "stochastic", 4, false, 8, 8, "sobol"}};
    std::vector<Lever> levers;
    for (size_t i = 0; i < all.size(); ++i)
        if (variants.empty() || std::find(variants.begin(), variants.end(), int(i)) != variants.end()) levers.push_back(all[i]);
    if (levers.empty()) {
        std::fprintf(stderr, "ghost-bench-pathtracer: --variants: expected indices in [0, %zu)\n", all.size());
        return 2;
    }
    if (files.empty()) {
        const fs::path src(GHOST_SOURCE_DIR);
        for (const char* f : {"bench/cycles/scenes/dragon_sky.json", "bench/cycles/scenes/cloud_sky.json", "scenes/cloud.json"})
            if (fs::exists(src / f)) files.push_back(src / f);
    }
    std::printf("levers: %d frames of 1 path per pixel per variant (unless the variant says more), %d interleaved rounds; "
                "variance = mean over pixels of one frame's luminance variance; efficiency = 1 / (variance x CPU ms per frame: the process's CPU time, every "
                "lavapipe thread, which other load on the machine moves far less than the wall clock), relative to the first\n\n",
                frames, repeats);
    std::printf("lane occupancy: tentative collisions (+1 per path) over the SIMD lanes a subgroup keeps busy while its "
                "busiest lane runs (subgroup size x its largest), from 2 more frames on a device compiling the kernel "
                "with GHOST_LANE_STATS; sampler independent unless the variant says sobol (whose variance is that of a frame's "
                "paths, a stratified block of the pixel's sequence)\n\n");
    std::printf("| scene | variant | ms/frame | CPU ms/frame | collisions/path | lane occupancy | image mean | variance | efficiency |\n"
                "|---|---|---|---|---|---|---|---|---|\n");
    gpu::DevicePtr switchDevice;
    // A device whose PathTracer kernels also count lane occupancy (subgroup operations; the counts cost time, so
    // the timed runs use the others).
    gpu::DevicePtr laneDevice = gpu::Device::create({});
    laneDevice->shaderCompiler().addDeviceDefine({"GHOST_LANE_STATS", ""});
    for (const fs::path& f : files) {
        std::vector<Result> sums(levers.size());
        for (int r = 0; r < repeats; ++r)
            for (size_t l = 0; l < levers.size(); ++l) {
                Properties props;
                props.set("lookup", levers[l].lookup);
                props.set("sampler", levers[l].sampler);
                props.set("pathsPerThread", levers[l].pathsPerThread);
                if (levers[l].switchGrids && !switchDevice) {
                    // A second device whose shaders select grid buffers with a switch (Device.cpp).
                    setenv("GHOST_NO_DYNAMIC_INDEXING", "1", 1);
                    switchDevice = gpu::Device::create({});
                    unsetenv("GHOST_NO_DYNAMIC_INDEXING");
                }
                Result x = benchScene(levers[l].switchGrids ? switchDevice : device, f, w, h, levers[l].spp, frames, "delta",
                                      props, true, levers[l].majorantBrick);
                sums[l].msPerFrame += x.msPerFrame / repeats, sums[l].pathsPerSecond += x.pathsPerSecond / repeats;
                sums[l].cpuMsPerFrame += x.cpuMsPerFrame / repeats;
                sums[l].collisionsPerPath += x.collisionsPerPath / repeats, sums[l].variance += x.variance / repeats;
                sums[l].mean += x.mean / repeats;
                if (r == 0)  // the same paths with either grid read: the indexed lane device serves every variant
                    sums[l].laneOccupancy =
                        benchScene(laneDevice, f, w, h, levers[l].spp, 2, "delta", props, false, levers[l].majorantBrick)
                            .laneOccupancy;
            }
        const double e0 = 1.0 / (sums[0].variance * sums[0].cpuMsPerFrame);
        for (size_t l = 0; l < levers.size(); ++l) {
            const Result& x = sums[l];
            std::printf("| %s | %s | %.1f | %.1f | %.1f | %.2f | %.5f | %.4g | %.2fx |\n", f.stem().string().c_str(),
                        levers[l].name.c_str(), x.msPerFrame, x.cpuMsPerFrame, x.collisionsPerPath, x.laneOccupancy, x.mean,
                        x.variance, 1.0 / (x.variance * x.cpuMsPerFrame) / e0);
        }
        std::fflush(stdout);
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    int frames = 8;
    uint32_t w = 256, h = 256, spp = 1;
    std::string only;
    bool levers = false;
    int repeats = 2;
    std::vector<fs::path> leverScenes;
    std::vector<int> variants;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        auto next = [&]() -> std::string {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "ghost-bench-pathtracer: %s needs a value\n", a.c_str());
                std::exit(2);
            }
            return argv[++i];
        };
        if (a == "--levers") levers = true;
        else if (a == "--repeats") repeats = std::atoi(next().c_str());
        else if (a == "--variants") {  // comma-separated indices into the lever list (default: all)
            std::string v = next();
            for (size_t p = 0; p < v.size();) {
                size_t q = v.find(',', p);
                variants.push_back(std::atoi(v.substr(p, q - p).c_str()));
                p = q == std::string::npos ? v.size() : q + 1;
            }
        }
        else if (a.size() > 5 && a.substr(a.size() - 5) == ".json") leverScenes.emplace_back(a);
        else if (a == "--frames") frames = std::atoi(next().c_str());
        else if (a == "--spp") spp = uint32_t(std::atoi(next().c_str()));
        else if (a == "--only") only = next();
        else if (a == "--res") {
            std::string v = next();
            if (std::sscanf(v.c_str(), "%ux%u", &w, &h) != 2) {
                std::fprintf(stderr, "ghost-bench-pathtracer: --res: expected WxH, got '%s'\n", v.c_str());
                return 2;
            }
        } else {
            std::fprintf(stderr, "usage: ghost-bench-pathtracer [--frames N] [--res WxH] [--spp N] [--only NAME]\n"
                                 "       ghost-bench-pathtracer --levers [--frames N] [--res WxH] [--repeats N] [--variants I,J] [SCENE.json ...]\n");
            return 2;
        }
    }
    if (frames < 1 || spp < 1 || repeats < 1 || (levers && frames < 2)) {
        std::fprintf(stderr, "ghost-bench-pathtracer: --frames, --spp and --repeats must be positive (--levers: 2 frames or more)\n");
        return 2;
    }
    try {
        gpu::DevicePtr device = gpu::Device::create({});
        passes::registerBuiltinPasses();
        if (levers) {
            std::printf("device: %s; %ux%u\n", device->info().name.c_str(), w, h);
            return benchLevers(device, leverScenes, w, h, frames, repeats, variants);
        }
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
