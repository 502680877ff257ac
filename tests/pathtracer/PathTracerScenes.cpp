// PathTracerScenes: procedural test assets, PathTracer renders and the CPU reference integrals (see the header).
#include "PathTracerScenes.h"

#include <gtest/gtest.h>
#include <openvdb/openvdb.h>

#include "GpuTestEnv.h"
#include "PassLibrary.h"
#include "PathTracer/PathTracer.h"
#include "core/File.h"
#include "graph/GraphRunner.h"
#include "scene/SceneGpu.h"

namespace ghost::test {

namespace fs = std::filesystem;

fs::path testFolder() {
    static fs::path dir = tempDir("pathtracer");
    return dir;
}

fs::path writeVdb(const std::string& file, const std::vector<std::string>& grids, int n, const GridFn& fn) {
    openvdb::initialize();
    openvdb::GridPtrVec out;
    for (const std::string& name : grids) {
        auto grid = openvdb::FloatGrid::create(0.f);
        grid->setName(name);
        grid->setGridClass(openvdb::GRID_FOG_VOLUME);
        auto acc = grid->getAccessor();
        for (int k = 0; k < n; ++k)
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i)
                    if (float v = fn(name, i, j, k); v != 0.f) acc.setValue(openvdb::Coord(i, j, k), v);
        out.push_back(grid);
    }
    fs::path p = testFolder() / file;
    openvdb::io::File f(p.string());
    f.write(out);
    f.close();
    return p;
}

fs::path writeScene(const std::string& file, const std::string& json) {
    fs::path p = testFolder() / file;
    writeTextFile(p, json);
    return p;
}

std::unique_ptr<Scene> loadGpuScene(const fs::path& file, uint32_t width, uint32_t height) {
    SceneLoadOptions o;
    o.volume.waitForFrames = true;
    o.volume.maxGridBytes = gpuDevice()->info().maxStorageBufferRange;
    auto scene = Scene::load(file, o);
    scene->camera().setResolution(width, height);
    SceneGpu::attach(gpuDevice(), *scene);
    return scene;
}

GraphRender renderGraph(Scene& scene, graph::RenderGraph& g, const std::string& output, uint32_t frames, uint32_t seed,
                        const FrameTime& timeOf) {
    graph::GraphRunner runner(gpuDevice(), g);
    const uint32_t w = uint32_t(scene.camera().gpuData().resolution.x), h = uint32_t(scene.camera().gpuData().resolution.y);
    runner.setResolution(w, h);
    runner.setScene(&scene);
    runner.setSeed(seed);
    GraphRender r;
    for (uint32_t f = 0; f < frames; ++f) {
        scene.gpu()->update(scene.update(timeOf ? timeOf(f) : 0.0, f));
        runner.renderFrame();
        r.frames.push_back(runner.readOutput(output));
    }
    for (const auto& pp : runner.plan()->passes())
        for (const auto& [key, value] : pp.pass->metrics()) r.metrics[pp.name + "." + key] = value;
    for (const std::string& name : runner.plan()->outputs()) r.lastOutputs.emplace(name, runner.readOutput(name));
    return r;
}

RenderResult renderPathTracer(Scene& scene, const Properties& props, uint32_t frames, uint32_t seed, double time) {
    passes::registerBuiltinPasses();
    graph::RenderGraph g("pathtracer_test");
    g.addPass("PT", "PathTracer", props);
    g.markOutput("PT.color");
    GraphRender gr = renderGraph(scene, g, "PT.color", frames, seed, [time](uint32_t) { return time; });
    RenderResult r;
    r.frames = std::move(gr.frames);
    r.discardedPaths = gr.metrics["PT.discardedPaths"];
    r.majorantViolations = gr.metrics["PT.majorantViolations"];
    r.truncatedPaths = gr.metrics["PT.truncatedPaths"];
    r.metrics = std::move(gr.metrics);
    return r;
}

void forEachShippedScene(uint32_t width, uint32_t height, const std::function<void(Scene&)>& fn) {
    for (const auto& entry : fs::directory_iterator(fs::path(GHOST_SOURCE_DIR) / "scenes")) {
        if (entry.path().extension() != ".json") continue;
        SCOPED_TRACE(entry.path().filename().string());
        auto scene = loadGpuScene(entry.path(), width, height);
        if (scene->volumes().size() > 1) continue;  // refused by the passes (one medium so far)
        fn(*scene);
    }
}

void expectFiniteAndLit(const std::vector<Image>& frames) {
    double sum = 0;
    for (const Image& img : frames)
        for (float v : img.rgba) {
            ASSERT_TRUE(std::isfinite(v));
            sum += v;
        }
    EXPECT_GT(sum, 0.0) << "an all-black image";
}

void expectNoTrouble(const std::map<std::string, double>& metrics) {
    for (const auto& [key, value] : metrics)
        for (const char* word : {"truncated", ".cut", "discarded", "Mismatches", "nonFinite", "majorantViolations"})
            if (key.find(word) != std::string::npos) {
                EXPECT_EQ(value, 0.0) << key;
                break;
            }
}

RayIntegral integrateRay(const Scene& scene, const Ray& ray, int steps, bool nearest) {
    RayIntegral r;
    if (scene.volumes().empty()) return r;
    const Volume& vol = scene.volumes()[0];
    const VolumeFrame& f = vol.frame();
    const VolumeGpuParams p = vol.gpuParams();
    // Clip to the world box outside which lookups are the background.
    const Bounds3f b = f.worldBounds;
    double t0 = ray.tMin, t1 = ray.tMax;
    for (int a = 0; a < 3; ++a) {
        const double o = (&ray.o.x)[a], d = (&ray.d.x)[a];
        const double lo = (&b.pMin.x)[a], hi = (&b.pMax.x)[a];
        if (d == 0.0) {
            if (o < lo || o > hi) return r;
            continue;
        }
        double ta = (lo - o) / d, tb = (hi - o) / d;
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta), t1 = std::min(t1, tb);
    }
    if (!(t0 < t1)) return r;
    const double dt = (t1 - t0) / steps;
    double tau = 0;
    for (int s = 0; s < steps; ++s) {
        const double t = t0 + (s + 0.5) * dt;
        const float3 x{float(ray.o.x + t * ray.d.x), float(ray.o.y + t * ray.d.y), float(ray.o.z + t * ray.d.z)};
        auto at = [&](const NanoGrid& g) {
            float4 i = g.worldToIndex() * float4{x.x, x.y, x.z, 1.f};
            if (nearest)
                return double(g.value({int(std::floor(i.x + 0.5f)), int(std::floor(i.y + 0.5f)), int(std::floor(i.z + 0.5f))}));
            return double(g.sampleTrilinear({i.x, i.y, i.z}));
        };
        const double sigma_t = f.density ? p.densityScale * at(*f.density) : 0.0;
        const double Tmid = std::exp(-(tau + 0.5 * sigma_t * dt));
        if (f.emission) {
            const double e = p.emissionScale * at(*f.emission);
            const double c[3] = {p.emissionColor.x, p.emissionColor.y, p.emissionColor.z};
            const double albedo[3] = {p.albedo.x, p.albedo.y, p.albedo.z};
            for (int ch = 0; ch < 3; ++ch) r.emission[ch] += (1.0 - albedo[ch]) * sigma_t * e * c[ch] * Tmid * dt;
        }
        tau += sigma_t * dt;
    }
    r.T = std::exp(-tau);
    return r;
}

double pixelFootprintMean(const Scene& scene, uint32_t x, uint32_t y, int k, const std::function<double(const Ray&)>& f) {
    double sum = 0;
    for (int j = 0; j < k; ++j)
        for (int i = 0; i < k; ++i)
            sum += f(scene.camera().primaryRay(float(x) + (float(i) + 0.5f) / float(k), float(y) + (float(j) + 0.5f) / float(k)));
    return sum / double(k * k);
}

SampleStats sampleStats(const std::vector<double>& v) {
    SampleStats s;
    s.n = v.size();
    if (v.empty()) return s;
    double sum = 0;
    for (double x : v) sum += x;
    s.mean = sum / double(v.size());
    double ss = 0;
    for (double x : v) ss += (x - s.mean) * (x - s.mean);
    s.stdError = v.size() > 1 ? std::sqrt(ss / double(v.size() - 1) / double(v.size())) : 0.0;
    return s;
}

}  // namespace ghost::test
