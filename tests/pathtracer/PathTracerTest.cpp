// PathTracerTest: the Null-Scattering path tracer is right (docs/algorithms.md section 6) on small procedural scenes:
// Beer-Lambert through an absorbing box, delta / ratio tracking against the integrated transmittance, an
// optically thin emissive box against the emission integral, NEE-only / phase-only / MIS agreeing on a
// heterogeneous scattering medium lit by a quad light and by the sky map, the white furnace with and without a
// diffuse surface, and no NaN/Inf on any shipped scene. Means are over pixels and frames of 16x16 renders;
// each check is |mean - expected| < 4 standard errors (about 99.99% two-sided for a normal mean) plus a small
// absolute tolerance for the reference's own quadrature and float error. Seeds are fixed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "GltfWriter.h"
#include "GpuTestEnv.h"
#include "PathTracerScenes.h"
#include "scene/SceneGpu.h"

using namespace ghost;
using namespace ghost::test;
namespace fs = std::filesystem;

namespace {

constexpr uint32_t kRes = 16;
constexpr double kSigmas = 4.0;  // |mean - expected| < kSigmas * SE + tolerance

// A 16^3 box of voxels mapped onto about [-0.5, 0.5]^3: voxel size 1/16, voxel centres centred on the origin.
const char* kBoxTransform = R"("transform": {"scale": 0.0625, "translate": [-0.46875, -0.46875, -0.46875]})";

fs::path boxGrid() {
    static fs::path p = writeVdb("box.vdb", {"density"}, 16, [](const std::string&, int, int, int) { return 1.f; });
    return p;
}

// Density inside [2, 14)^3 only, emission 1 on all of [0, 16)^3: the emission is exactly 1 wherever sigma_t > 0.
fs::path emissiveBoxGrid() {
    static fs::path p = writeVdb("emissive_box.vdb", {"density", "emission"}, 16, [](const std::string& g, int i, int j, int k) {
        if (g == "emission") return 1.f;
        return (i >= 2 && i < 14 && j >= 2 && j < 14 && k >= 2 && k < 14) ? 1.f : 0.f;
    });
    return p;
}

// A smooth heterogeneous density in [0.05, 1] (three products of sines), so majorant cells differ.
fs::path blobGrid() {
    static fs::path p = writeVdb("blob.vdb", {"density"}, 16, [](const std::string&, int i, int j, int k) {
        float v = 0.5f + 0.45f * std::sin(0.7f * float(i)) * std::cos(0.5f * float(j)) * std::sin(0.9f * float(k) + 0.3f);
        return v;
    });
    return p;
}

std::string sceneJson(const fs::path& vdb, const std::string& volumeExtra, const std::string& rest,
                      const std::string& camera = R"({"position": [0.0, 0.0, 3.0], "target": [0.0, 0.0, 0.0], "fovY": 12})") {
    return std::string("{\n\"camera\": ") + camera + ",\n\"volumes\": [{\"name\": \"box\", \"file\": \"" + vdb.string() +
           "\", " + kBoxTransform + (volumeExtra.empty() ? "" : ", " + volumeExtra) + "}]" +
           (rest.empty() ? "" : ",\n" + rest) + ",\n\"render\": {\"resolution\": [16, 16], \"maxBounces\": 8}\n}\n";
}

Properties ptProps(uint32_t spp, const std::string& mis, int maxBounces = -1, const std::string& tracking = "delta",
                   const std::string& sampler = "independent") {
    Properties p;
    p.set("spp", spp);
    p.set("sampler", sampler);
    p.set("mis", mis);
    p.set("tracking", tracking);
    if (maxBounces >= 0) p.set("maxBounces", uint32_t(maxBounces));
    return p;
}

double channelMean(const float* px) { return (double(px[0]) + double(px[1]) + double(px[2])) / 3.0; }

// Per (pixel, frame): value(channel c, or the channel mean for c < 0) - expected(x, y).
std::vector<double> residuals(const RenderResult& r, int c, const std::function<double(uint32_t, uint32_t)>& expected) {
    std::vector<double> d;
    for (const Image& img : r.frames)
        for (uint32_t y = 0; y < img.height; ++y)
            for (uint32_t x = 0; x < img.width; ++x) {
                const float* px = img.pixel(x, y);
                d.push_back((c < 0 ? channelMean(px) : double(px[c])) - expected(x, y));
            }
    return d;
}

void expectZeroMean(const std::vector<double>& d, double tolerance, const std::string& what) {
    SampleStats s = sampleStats(d);
    EXPECT_LT(std::abs(s.mean), kSigmas * s.stdError + tolerance)
        << what << ": mean residual " << s.mean << ", standard error " << s.stdError << ", n = " << s.n;
    std::printf("[ stats    ] %s: mean residual %.5f, SE %.5f, n = %zu\n", what.c_str(), s.mean, s.stdError, s.n);
}

void expectClean(const RenderResult& r) {
    EXPECT_EQ(r.discardedPaths, 0.0) << "non-finite paths";
    EXPECT_EQ(r.majorantViolations, 0.0) << "sigma_t > mu_bar at tentative collisions";
    EXPECT_EQ(r.truncatedPaths, 0.0) << "paths cut short by a safety limit or the driver's loop limit";
}

// A smooth 64x32 lat-long sky (DESIGN.md mapping): a blue gradient and a broad warm lobe around a low sun, so that
// phase-only sampling converges at test sample counts (a real sky's tiny sun makes its estimate heavy-tailed).
fs::path smoothSky() {
    static fs::path p = [] {
        const uint32_t w = 64, h = 32;
        Image img(w, h, 1.f);
        const float3 sun = normalize(float3{0.6f, 0.35f, -0.7f});
        for (uint32_t y = 0; y < h; ++y)
            for (uint32_t x = 0; x < w; ++x) {
                const float theta = float(M_PI) * (float(y) + 0.5f) / float(h), phi = 2.f * float(M_PI) * ((float(x) + 0.5f) / float(w) - 0.5f);
                const float3 d{std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi)};
                const float lobe = std::pow(std::max(0.f, dot(d, sun)), 8.f), up = 0.5f + 0.5f * d.y;
                float* px = img.pixel(x, y);
                px[0] = 0.3f * up + 4.f * lobe, px[1] = 0.4f * up + 3.f * lobe, px[2] = 0.6f * up + 2.f * lobe;
            }
        fs::path file = testFolder() / "smooth_sky.exr";
        writeExr(file, img);
        return file;
    }();
    return p;
}

// A diffuse (roughness 1, metallic 0) square floor at height y, `size` on a side, centred on the y axis, facing up.
fs::path floorGltf(const std::string& file, float3 color, float y, float size) {
    gen::GltfWriter gltf;
    int m = gltf.addMaterial("floor", color, 1.f, 0.f);
    gltf.addQuad({0.f, y, 0.f}, {size, 0.f, 0.f}, {0.f, 0.f, -size}, m);
    const fs::path path = testFolder() / file;
    gltf.writeGltf(path);
    return path;
}

class PathTracerTest : public GpuTest {};

}  // namespace

// (a) An absorbing box under a constant white sky: each pixel is exp(-integral of sigma_t) in the mean (the CPU
// integral of the same trilinear grid over the pixel's footprint, 3x3 rays). Tolerance 4 SE + 2e-3.
TEST_F(PathTracerTest, AbsorbingBoxUnderConstantSkyIsBeerLambert) {
    auto scene = loadGpuScene(writeScene("absorbing.json", sceneJson(boxGrid(), R"("densityScale": 2.0, "albedo": [0, 0, 0])",
                                                                      R"("environment": {"color": [1, 1, 1]})")),
                              kRes, kRes);
    std::vector<double> expected(kRes * kRes);
    for (uint32_t y = 0; y < kRes; ++y)
        for (uint32_t x = 0; x < kRes; ++x)
            expected[y * kRes + x] = pixelFootprintMean(*scene, x, y, 3, [&](const Ray& r) { return integrateRay(*scene, r).T; });
    // The box fills the view: transmittance about exp(-2).
    EXPECT_NEAR(expected[(kRes / 2) * kRes + kRes / 2], std::exp(-2.0), 0.01);
    RenderResult r = renderPathTracer(*scene, ptProps(32, "mis"), 4);
    expectClean(r);
    for (int c = 0; c < 3; ++c)
        expectZeroMean(residuals(r, c, [&](uint32_t x, uint32_t y) { return expected[y * kRes + x]; }), 2e-3,
                       std::string("absorbing box, channel ") + char('0' + c));
}

// Delta tracking, ratio tracking with and without roulette (shaders/volume/Tracking.glsl) against the integrated
// transmittance of a heterogeneous grid, over 512 random rays x 512 streams each (tolerance 4 SE + 1e-3); regular
// tracking (volume/RegularTracking.glsl) against the integral of the nearest-voxel density, ray by ray.
TEST_F(PathTracerTest, DeltaAndRatioTrackingMatchTheTransmittance) {
    auto scene = loadGpuScene(writeScene("blob_tracking.json", sceneJson(blobGrid(), R"("densityScale": 3.0)", "")), kRes, kRes);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0.f, 1.f);
    struct V4 {
        float x, y, z, w;
    };
    std::vector<V4> rays;
    std::vector<double> expected, expectedNearest;
    const uint32_t count = 512, samples = 512;
    for (uint32_t i = 0; i < count; ++i) {
        float3 target{u(rng) - 0.5f, u(rng) - 0.5f, u(rng) - 0.5f};
        float3 origin = normalize(float3{u(rng) - 0.5f, u(rng) - 0.5f, u(rng) - 0.5f}) * 2.f;
        Ray ray{origin, normalize(target - origin), 0.f, i % 3 == 0 ? length(target - origin) : kInf};
        rays.push_back({ray.o.x, ray.o.y, ray.o.z, ray.tMin});
        rays.push_back({ray.d.x, ray.d.y, ray.d.z, ray.tMax});
        expected.push_back(integrateRay(*scene, ray, 4096).T);
        expectedNearest.push_back(integrateRay(*scene, ray, 8192, true).T);
    }
    auto in = device->createBuffer({rays.size() * sizeof(V4), gpu::MemoryType::DeviceLocal, "rays"});
    device->upload(*in, rays.data(), rays.size() * sizeof(V4));
    // The trackers with the trilinear lookup, then with the PathTracer's stochastic one (one voxel drawn with its
    // trilinear weight per lookup, lookup: stochastic): both must be unbiased for the trilinear medium.
    for (bool stochastic : {false, true}) {
        SCOPED_TRACE(stochastic ? "stochastic lookup" : "trilinear lookup");
        std::vector<gpu::ShaderDefine> defines;
        if (stochastic) defines.push_back({"GHOST_STOCHASTIC_LOOKUP", ""});
        auto kernel = gpu::ComputePipeline::create(
            device, {fs::path(GHOST_SOURCE_DIR) / "tests/pathtracer/kernels/Transmittance.comp", defines, {}, true},
            stochastic ? "Transmittance (stochastic lookup)" : "Transmittance");
        // Batches of 64 streams per dispatch: lavapipe ends a top-level loop after 65535 nested iterations.
        std::vector<V4> est(count, V4{0, 0, 0, 0});
        const uint32_t batch = 64;
        for (uint32_t b = 0; b < samples / batch; ++b) {
            auto out = device->createBuffer({count * sizeof(V4), gpu::MemoryType::DeviceLocal, "estimates"});
            gpu::ShaderVars vars(kernel);
            scene->gpu()->bind(vars);
            vars["Rays"] = in;
            vars["Out"] = out;
            vars["pc"]["count"] = count;
            vars["pc"]["samples"] = batch;
            vars["pc"]["seed"] = 3u + b;
            auto cmd = device->createCommandList("transmittance");
            cmd->dispatchThreads(vars, count);
            device->submitAndWait(*cmd);
            std::vector<uint8_t> bytes = device->readback(*out);
            std::vector<V4> part(count);
            std::memcpy(part.data(), bytes.data(), count * sizeof(V4));
            for (uint32_t i = 0; i < count; ++i)
                for (int e = 0; e < 4; ++e) (&est[i].x)[e] += (&part[i].x)[e] / float(samples / batch);
        }
        const char* names[3] = {"delta tracking", "ratio tracking with roulette", "ratio tracking"};
        for (int e = 0; e < 3; ++e) {
            std::vector<double> d;
            for (uint32_t i = 0; i < count; ++i) d.push_back(double((&est[i].x)[e]) - expected[i]);
            expectZeroMean(d, 1e-3, std::string(names[e]) + (stochastic ? ", stochastic lookup" : ""));
        }
        if (stochastic) continue;  // regular tracking reads the nearest voxel either way
        // Regular tracking is deterministic: the voxel DDA's exp(-sum sigma_t dt) equals the CPU integral of the
        // nearest-voxel density per ray (tolerance 3e-3: the CPU midpoint rule over step discontinuities).
        double worst = 0;
        for (uint32_t i = 0; i < count; ++i) worst = std::max(worst, std::abs(double(est[i].w) - expectedNearest[i]));
        EXPECT_LT(worst, 3e-3) << "regular tracking transmittance vs the nearest-voxel integral";
        std::printf("[ stats    ] regular tracking: largest |T - integral| over %u rays %.2e\n", count, worst);
    }
}

// (c) An optically thin (tau about 0.04) absorbing, emitting box on black: the emitted radiance is
// Le (1 - T) exactly where the emission is constant over the medium; T integrated on the CPU. Tolerance
// 4 SE + 1e-3 (Le = 8 (1, 0.5, 0.25): radiance about 0.3 in red).
TEST_F(PathTracerTest, OpticallyThinEmissiveBoxMatchesTheEmissionIntegral) {
    auto scene = loadGpuScene(writeScene("emissive.json",
                                         sceneJson(emissiveBoxGrid(),
                                                   R"("densityScale": 0.0625, "albedo": [0, 0, 0], "emissionGrid": "emission",)"
                                                   R"( "emissionScale": 8.0, "emissionColor": [1.0, 0.5, 0.25])",
                                                   "")),
                              kRes, kRes);
    const double Le[3] = {8.0, 4.0, 2.0};
    std::vector<double> T(kRes * kRes);
    for (uint32_t y = 0; y < kRes; ++y)
        for (uint32_t x = 0; x < kRes; ++x)
            T[y * kRes + x] = pixelFootprintMean(*scene, x, y, 3, [&](const Ray& r) { return integrateRay(*scene, r).T; });
    // The centre ray crosses 12 voxels of density 1 (sigma_t = 1/16 per world unit... over 12/16 units).
    EXPECT_NEAR(T[(kRes / 2) * kRes + kRes / 2], std::exp(-0.0625 * 12.0 / 16.0), 2e-3);
    // The CPU emission integral agrees with Le (1 - T) (a check of the reference itself).
    const Ray centre = scene->camera().primaryRay(kRes / 2.f, kRes / 2.f);
    RayIntegral ci = integrateRay(*scene, centre, 4096);
    EXPECT_NEAR(ci.emission[0], Le[0] * (1.0 - ci.T), 1e-3);
    RenderResult r = renderPathTracer(*scene, ptProps(32, "mis"), 8);
    expectClean(r);
    for (int c = 0; c < 3; ++c)
        expectZeroMean(residuals(r, c, [&](uint32_t x, uint32_t y) { return Le[c] * (1.0 - T[y * kRes + x]); }), 1e-3,
                       std::string("emissive box, channel ") + char('0' + c));
}

// (b) NEE only, phase only and MIS give the same mean on a heterogeneous, anisotropic (g = 0.6), coloured
// scattering medium, lit by a quad light (no environment) and by a smooth sky map (importance sampled). Paired differences per
// pixel and frame against MIS (same streams, so the pairs are correlated and the paired SE is the right one).
// Tolerance 4 SE + 2e-3.
TEST_F(PathTracerTest, NeePhaseAndMisAgreeUnderAQuadLightAndTheSky) {
    const std::string medium = R"("densityScale": 4.0, "albedo": [0.9, 0.7, 0.5], "anisotropy": 0.6)";
    const std::string camera = R"({"position": [0.0, 0.3, 2.6], "target": [0.0, 0.0, 0.0], "fovY": 28})";
    struct Case {
        const char* name;
        std::string rest;
    } cases[] = {
        {"quad light", R"("lights": [{"type": "quad", "position": [0.0, 0.75, 0.0], "u": [0.5, 0.0, 0.0], "v": [0.0, 0.0, 0.5], "radiance": [12, 12, 12]}])"},
        {"sky", "\"environment\": {\"file\": \"" + smoothSky().string() + "\"}"},
    };
    for (const Case& c : cases) {
        auto scene = loadGpuScene(writeScene(std::string("mis_") + c.name[0] + ".json", sceneJson(blobGrid(), medium, c.rest, camera)),
                                  kRes, kRes);
        RenderResult mis = renderPathTracer(*scene, ptProps(8, "mis", 3), 8);
        expectClean(mis);
        for (const char* other : {"nee", "phase"}) {
            RenderResult r = renderPathTracer(*scene, ptProps(8, other, 3), 8);
            expectClean(r);
            std::vector<double> d;
            for (size_t f = 0; f < r.frames.size(); ++f)
                for (uint32_t y = 0; y < kRes; ++y)
                    for (uint32_t x = 0; x < kRes; ++x)
                        d.push_back(channelMean(r.frames[f].pixel(x, y)) - channelMean(mis.frames[f].pixel(x, y)));
            expectZeroMean(d, 2e-3, std::string(c.name) + ": " + other + " - mis");
        }
    }
}

// (d) White furnace: an albedo-1 heterogeneous medium (g = 0.5) under a uniform white sky returns 1 in every
// pixel; so does a white diffuse floor (metallic 0: albedo exactly 1 in bsdf.glsl) cutting through it. 1024
// bounces make truncation negligible at this optical depth. Tolerance 4 SE + 1e-3.
TEST_F(PathTracerTest, WhiteFurnaceReturnsOneWithAndWithoutASurface) {
    const fs::path floor = floorGltf("furnace_floor.gltf", {1, 1, 1}, -0.1f, 1.2f);
    const std::string medium = R"("densityScale": 4.0, "albedo": [1, 1, 1], "anisotropy": 0.5)";
    const std::string camera = R"({"position": [0.0, 0.8, 2.6], "target": [0.0, 0.0, 0.0], "fovY": 40})";
    const std::string sky = R"("environment": {"color": [1, 1, 1]})";
    const std::string withFloor = sky + ",\n\"meshes\": [{\"file\": \"" + floor.string() + "\"}]";
    int index = 0;
    for (const auto& [name, rest] : {std::pair{"medium", sky}, std::pair{"medium and floor", withFloor}}) {
        auto scene = loadGpuScene(writeScene("furnace_" + std::to_string(index++) + ".json", sceneJson(blobGrid(), medium, rest, camera)),
                                  kRes, kRes);
        for (const char* mis : {"mis", "phase"}) {
            RenderResult r = renderPathTracer(*scene, ptProps(16, mis, 1024), 8);
            expectClean(r);
            expectZeroMean(residuals(r, -1, [](uint32_t, uint32_t) { return 1.0; }), 1e-3,
                           std::string("white furnace (") + name + "), mis " + mis);
        }
    }
}

// (e) Every shipped scene renders finite values (no NaN or Inf reaches the output, none was dropped), no
// tentative collision sees sigma_t above its majorant and no path is cut short (every limit of
// shaders/limits.glsl reads zero); 64x64, 2 frames, the scene's own bounce limit.
TEST_F(PathTracerTest, ShippedScenesRenderFiniteImages) {
    forEachShippedScene(64, 64, [](Scene& scene) {
        RenderResult r = renderPathTracer(scene, ptProps(1, "mis"), 2);
        expectClean(r);
        expectFiniteAndLit(r.frames);
    });
}

// Next-event estimation of the sky needs envSample's pdf to match the directions it draws: the importance-sampled
// integral of the sunrise sky (mean of L / pdf over 4096 threads x 64 samples) equals the exact integral of the
// piecewise-constant map over the sphere (sum of texel radiance times texel solid angle, on the CPU). Tolerance
// 4 SE + 0.5% of the integral. (The uniform estimate is printed too; it is noisy because of the sun.)
TEST_F(PathTracerTest, SkyImportanceSamplingIntegratesTheMap) {
    auto scene = loadGpuScene(writeScene("sky.json", sceneJson(blobGrid(), "", R"("environment": {"file": "${SHARED}/assets/exr/blender_sunrise_1k_dwab.exr"})")),
                              kRes, kRes);
    const EnvMap& env = *scene->environment();
    double exact[3] = {0, 0, 0};
    for (uint32_t y = 0; y < env.height(); ++y) {
        const double th0 = M_PI * y / env.height(), th1 = M_PI * (y + 1) / env.height();
        const double omega = 2.0 * M_PI / env.width() * (std::cos(th0) - std::cos(th1));
        for (uint32_t x = 0; x < env.width(); ++x)
            for (int c = 0; c < 3; ++c) exact[c] += omega * env.texels()[(size_t(y) * env.width() + x) * 4 + c];
    }
    auto kernel = gpu::ComputePipeline::create(
        device, {fs::path(GHOST_SOURCE_DIR) / "tests/pathtracer/kernels/EnvIntegral.comp", {}, {}, true}, "EnvIntegral");
    const uint32_t count = 4096, samples = 64;
    auto out = device->createBuffer({count * 32, gpu::MemoryType::DeviceLocal, "env.integral"});
    gpu::ShaderVars vars(kernel);
    scene->gpu()->bind(vars);
    vars["Out"] = out;
    vars["pc"]["count"] = count;
    vars["pc"]["samples"] = samples;
    auto cmd = device->createCommandList("env.integral");
    cmd->dispatchThreads(vars, count);
    device->submitAndWait(*cmd);
    std::vector<uint8_t> bytes = device->readback(*out);
    std::vector<float> v(count * 8);
    std::memcpy(v.data(), bytes.data(), v.size() * 4);
    for (int c = 0; c < 3; ++c) {
        std::vector<double> d, uni;
        for (uint32_t i = 0; i < count; ++i) {
            d.push_back(double(v[8 * i + c]) - exact[c]);
            uni.push_back(v[8 * i + 4 + c]);
        }
        SampleStats b = sampleStats(uni);
        std::printf("[ stats    ] sky integral, channel %d: exact %.5f, uniform sampling %.5f (SE %.5f)\n", c, exact[c], b.mean,
                    b.stdError);
        expectZeroMean(d, 0.005 * exact[c], "sky integral, importance sampled - exact");
    }
}

// The regular-tracking mode (the Baseline's voxel DDA, for comparison) is a consistent estimator of its own,
// nearest-voxel medium: Beer-Lambert through the absorbing box (CPU integral of the nearest density, 3x3 rays per
// pixel), the white furnace, and NEE / phase / MIS agreeing under the quad light. Tolerances as above.
TEST_F(PathTracerTest, RegularTrackingIsConsistentForItsNearestVoxelMedium) {
    {
        auto scene = loadGpuScene(writeScene("absorbing_regular.json", sceneJson(boxGrid(), R"("densityScale": 2.0, "albedo": [0, 0, 0])",
                                                                                  R"("environment": {"color": [1, 1, 1]})")),
                                  kRes, kRes);
        std::vector<double> expected(kRes * kRes);
        for (uint32_t y = 0; y < kRes; ++y)
            for (uint32_t x = 0; x < kRes; ++x)
                expected[y * kRes + x] =
                    pixelFootprintMean(*scene, x, y, 3, [&](const Ray& r) { return integrateRay(*scene, r, 4096, true).T; });
        RenderResult r = renderPathTracer(*scene, ptProps(32, "mis", -1, "regular"), 4);
        expectClean(r);
        expectZeroMean(residuals(r, -1, [&](uint32_t x, uint32_t y) { return expected[y * kRes + x]; }), 2e-3,
                       "regular tracking, absorbing box");
    }
    {
        const std::string camera = R"({"position": [0.0, 0.8, 2.6], "target": [0.0, 0.0, 0.0], "fovY": 40})";
        auto scene = loadGpuScene(writeScene("furnace_regular.json", sceneJson(blobGrid(), R"("densityScale": 4.0, "albedo": [1, 1, 1], "anisotropy": 0.5)",
                                                                               R"("environment": {"color": [1, 1, 1]})", camera)),
                                  kRes, kRes);
        RenderResult r = renderPathTracer(*scene, ptProps(16, "mis", 1024, "regular"), 16, 5);
        expectClean(r);
        expectZeroMean(residuals(r, -1, [](uint32_t, uint32_t) { return 1.0; }), 1e-3, "regular tracking, white furnace");
    }
    {
        const std::string camera = R"({"position": [0.0, 0.3, 2.6], "target": [0.0, 0.0, 0.0], "fovY": 28})";
        auto scene = loadGpuScene(
            writeScene("mis_regular.json",
                       sceneJson(blobGrid(), R"("densityScale": 4.0, "albedo": [0.9, 0.7, 0.5], "anisotropy": 0.6)",
                                 R"("lights": [{"type": "quad", "position": [0.0, 0.75, 0.0], "u": [0.5, 0.0, 0.0], "v": [0.0, 0.0, 0.5], "radiance": [12, 12, 12]}])",
                                 camera)),
            kRes, kRes);
        RenderResult mis = renderPathTracer(*scene, ptProps(8, "mis", 3, "regular"), 24, 5);
        for (const char* other : {"nee", "phase"}) {
            RenderResult r = renderPathTracer(*scene, ptProps(8, other, 3, "regular"), 24, 5);
            expectClean(r);
            std::vector<double> d;
            for (size_t f = 0; f < r.frames.size(); ++f)
                for (uint32_t y = 0; y < kRes; ++y)
                    for (uint32_t x = 0; x < kRes; ++x)
                        d.push_back(channelMean(r.frames[f].pixel(x, y)) - channelMean(mis.frames[f].pixel(x, y)));
            expectZeroMean(d, 2e-3, std::string("regular tracking, quad light: ") + other + " - mis");
        }
    }
}

// The sampler's low-discrepancy draws (sampler: sobol; shaders/qmc.glsl) through the stream API the path sampler
// uses (tests/pathtracer/kernels/QmcDraws.comp): for each of 64 pixels, samples 0..255 and 256..511 of every 2D
// pair a vertex draws form a (0, 8, 2)-net (each of the 9 shapes of elementary interval of area 1/256 holds exactly
// one point), and so do the 1D draws in 1D; the draw past kQmcDraws hashes (not stratified: a random 256 leaves
// about 94 of 256 intervals empty). The scrambles differ between pixels: the first points of the 64 pixels spread
// over [0, 1) (each quarter holds 4 or more of the 64, about 16 expected; a false failure ~1e-3 per quarter), and
// within a pixel the two pairs are uncorrelated (|r| < 0.2 over 512 samples: 4.5 standard deviations). Breaking
// Sobol's second dimension or the scramble breaks the nets.
namespace {
// Whether points 2D points p[first .. first + 2^m) (x, y interleaved with `stride`, offsets ox, oy) form a
// (0, m, 2)-net in base 2; `why` says which interval failed.
bool isNet(const std::vector<float>& v, size_t stride, size_t first, int m, size_t ox, size_t oy, std::string& why) {
    const size_t n = size_t(1) << m;
    for (int a = oy == SIZE_MAX ? m : 0; a <= m; ++a) {  // 1D: the single shape 2^m x 1
        const size_t nx = size_t(1) << a, ny = size_t(1) << (m - a);
        std::vector<int> count(n, 0);
        for (size_t i = first; i < first + n; ++i) {
            const size_t cx = std::min(nx - 1, size_t(double(v[i * stride + ox]) * double(nx)));
            const size_t cy = oy == SIZE_MAX ? 0 : std::min(ny - 1, size_t(double(v[i * stride + oy]) * double(ny)));
            ++count[cy * nx + cx];
        }
        for (size_t c = 0; c < n; ++c)
            if (count[c] != 1) {
                why = "interval " + std::to_string(nx) + "x" + std::to_string(ny) + " cell " + std::to_string(c) + " holds " +
                      std::to_string(count[c]) + " points";
                return false;
            }
    }
    return true;
}
}  // namespace

TEST_F(PathTracerTest, SobolDrawsAreScrambledNetsPerPixelAndDraw) {
    const uint32_t samples = 512, streams = 64, stride = 6;
    auto kernel = gpu::ComputePipeline::create(
        gpuDevice(), {fs::path(GHOST_SOURCE_DIR) / "tests/pathtracer/kernels/QmcDraws.comp", {}, {}, true}, "QmcDraws");
    auto out = outputBuffer(uint64_t(samples) * streams * stride * 4, "draws");
    gpu::ShaderVars vars(kernel);
    vars["Out"] = out;
    vars["pc"]["samples"] = samples;
    vars["pc"]["streams"] = streams;
    vars["pc"]["seed"] = 3u;
    auto cmd = gpuDevice()->createCommandList("qmc draws");
    cmd->dispatchThreads(vars, samples, streams);
    gpuDevice()->submitAndWait(*cmd);
    const std::vector<float> all = fromGpu<float>(out, size_t(samples) * streams * stride);

    int failures = 0;
    double worstCorrelation = 0;
    for (uint32_t s = 0; s < streams; ++s) {
        const std::vector<float> v(all.begin() + ptrdiff_t(size_t(s) * samples * stride),
                                   all.begin() + ptrdiff_t(size_t(s + 1) * samples * stride));
        for (size_t first : {size_t(0), size_t(256)}) {
            std::string why;
            const struct {
                const char* what;
                size_t ox, oy;
            } draws[] = {{"first pair", 0, 1}, {"1D draw", 2, SIZE_MAX}, {"second pair", 3, 4}};
            for (const auto& d : draws)
                if (!isNet(v, stride, first, 8, d.ox, d.oy, why) && ++failures <= 5)
                    ADD_FAILURE() << "pixel " << s << ", samples " << first << ".." << first + 255 << ": the " << d.what
                                  << " is not a (0, 8, 2)-net: " << why;
            if (isNet(v, stride, first, 8, 5, SIZE_MAX, why))
                ADD_FAILURE() << "pixel " << s << ": draw 8 (past kQmcDraws) is stratified; it should hash";
        }
        // The two pairs of one sample are randomized independently: uncorrelated over the pixel's samples.
        double mx = 0, my = 0, sxy = 0, sxx = 0, syy = 0;
        for (uint32_t i = 0; i < samples; ++i) mx += v[i * stride], my += v[i * stride + 3];
        mx /= samples, my /= samples;
        for (uint32_t i = 0; i < samples; ++i) {
            const double dx = v[i * stride] - mx, dy = v[i * stride + 3] - my;
            sxy += dx * dy, sxx += dx * dx, syy += dy * dy;
        }
        const double r = sxy / std::sqrt(sxx * syy);
        worstCorrelation = std::max(worstCorrelation, std::abs(r));
        EXPECT_LT(std::abs(r), 0.2) << "pixel " << s << ": the two pairs are correlated";
    }
    // Pixels get different scrambles: their first points spread over [0, 1).
    for (size_t o : {size_t(0), size_t(1), size_t(2)}) {
        int quarter[4] = {};
        for (uint32_t s = 0; s < streams; ++s) ++quarter[std::min(3, int(all[size_t(s) * samples * stride + o] * 4.f))];
        for (int q = 0; q < 4; ++q)
            EXPECT_GE(quarter[q], 4) << "component " << o << ": " << quarter[q] << " of 64 pixels start in quarter " << q;
    }
    std::printf("[ stats    ] sobol draws: %u pixels x 2 blocks of 256 samples, %d nets broken, worst |r| between pairs %.3f\n",
                streams, failures, worstCorrelation);
}

// sampler: sobol against independent on the heterogeneous blob lit by a quad light and a dim sky above a diffuse floor (3
// scattering vertices, 16x16): unbiased (6 seeds x 64 paths per pixel of each sampler, paired per seed and pixel,
// all independent: |mean difference| < 4 SE + 1e-3) and less noisy (mean squared error against a 1024-path
// independent reference, whose own variance is about 1/16 of the independent run's, below 0.7 of the independent
// sampler's; also with the 64 paths as 4 frames of 16, where frames continue the pixel's sequence). Measured: 0.13x
// (the floor's direct light from the quad is a smooth 2D integrand: stratified, its error falls faster than 1/N);
// over 30 seeds 0.17x, the mean difference 0.4 SE.
TEST_F(PathTracerTest, SobolSamplerIsUnbiasedAndLessNoisy) {
    const fs::path floor = floorGltf("sobol_floor.gltf", {0.7f, 0.7f, 0.7f}, -0.45f, 2.4f);
    const std::string medium = R"("densityScale": 3.0, "albedo": [0.9, 0.7, 0.5], "anisotropy": 0.3)";
    const std::string camera = R"({"position": [0.0, 0.6, 2.8], "target": [0.0, -0.1, 0.0], "fovY": 40})";
    // Two lights, so that next-event estimation chooses (the sobol sampler rescales the point's first coordinate).
    const std::string rest = "\"meshes\": [{\"file\": \"" + floor.string() +
                             R"("}], "lights": [{"type": "quad", "position": [-0.25, 0.9, -0.25], "u": [0.5, 0.0, 0.0], "v": [0.0, 0.0, 0.5], "radiance": [10, 10, 10]}],)"
                             R"( "environment": {"color": [0.2, 0.25, 0.35]})";
    auto scene = loadGpuScene(writeScene("sobol.json", sceneJson(blobGrid(), medium, rest, camera)), kRes, kRes);

    RenderResult ref = renderPathTracer(*scene, ptProps(64, "mis", 3), 16, 101);
    expectClean(ref);
    std::vector<double> reference(size_t(kRes) * kRes, 0.0);
    for (const Image& img : ref.frames)
        for (uint32_t y = 0; y < kRes; ++y)
            for (uint32_t x = 0; x < kRes; ++x) reference[y * kRes + x] += channelMean(img.pixel(x, y)) / double(ref.frames.size());

    // One estimate per pixel from `frames` frames of `spp` paths (their mean).
    auto estimate = [&](const std::string& sampler, uint32_t spp, uint32_t frames, uint32_t seed) {
        RenderResult r = renderPathTracer(*scene, ptProps(spp, "mis", 3, "delta", sampler), frames, seed);
        expectClean(r);
        std::vector<double> e(size_t(kRes) * kRes, 0.0);
        for (const Image& img : r.frames)
            for (uint32_t y = 0; y < kRes; ++y)
                for (uint32_t x = 0; x < kRes; ++x) e[y * kRes + x] += channelMean(img.pixel(x, y)) / double(frames);
        return e;
    };
    const uint32_t seeds = 6;
    double mseIndependent = 0, mseSobol = 0, mseSobolFrames = 0;
    std::vector<double> diff;
    for (uint32_t k = 0; k < seeds; ++k) {
        const std::vector<double> ind = estimate("independent", 64, 1, 1 + k), sob = estimate("sobol", 64, 1, 1 + k),
                                  sobFrames = estimate("sobol", 16, 4, 21 + k);
        for (size_t p = 0; p < ind.size(); ++p) {
            diff.push_back(sob[p] - ind[p]);
            mseIndependent += (ind[p] - reference[p]) * (ind[p] - reference[p]);
            mseSobol += (sob[p] - reference[p]) * (sob[p] - reference[p]);
            mseSobolFrames += (sobFrames[p] - reference[p]) * (sobFrames[p] - reference[p]);
        }
    }
    expectZeroMean(diff, 1e-3, "sobol - independent, 64 paths per pixel");
    std::printf("[ stats    ] MSE against the reference: independent %.3g, sobol %.3g (%.2fx), sobol as 4 frames %.3g (%.2fx)\n",
                mseIndependent, mseSobol, mseSobol / mseIndependent, mseSobolFrames, mseSobolFrames / mseIndependent);
    EXPECT_LT(mseSobol, 0.7 * mseIndependent) << "the sobol sampler should be less noisy at equal paths";
    EXPECT_LT(mseSobolFrames, 0.7 * mseIndependent) << "frames should continue the pixel's sequence";
}

// pathsPerThread (a thread's paths of one dispatch in one loop over segments, the next path starting as one ends)
// changes the schedule, not the image: 8 paths per pixel per frame as 1, 3 (dispatches of 3, 3 and 2) and 8 per
// thread give the same bits on the quad-lit blob over a floor, with either sampler, and the same paths and
// collisions. On lavapipe, whose loop limiter ends a top-level loop after about 65535 nested iterations
// (limits.glsl), a thread given far too many paths of a dense medium is cut short: the cut is counted
// (cutByDriverLoopLimit), never silent; 2 paths per thread of the same medium are not cut, and the automatic
// choice (0) picks 1 there and 8 on the blob.
TEST_F(PathTracerTest, PathsPerThreadChangesTheScheduleNotTheImage) {
    const fs::path floor = floorGltf("schedule_floor.gltf", {0.7f, 0.7f, 0.7f}, -0.45f, 2.4f);
    const std::string camera = R"({"position": [0.0, 0.6, 2.8], "target": [0.0, -0.1, 0.0], "fovY": 40})";
    const std::string rest = "\"meshes\": [{\"file\": \"" + floor.string() +
                             R"("}], "lights": [{"type": "quad", "position": [-0.25, 0.9, -0.25], "u": [0.5, 0.0, 0.0], "v": [0.0, 0.0, 0.5], "radiance": [10, 10, 10]}])";
    auto scene = loadGpuScene(writeScene("schedule.json", sceneJson(blobGrid(), R"("densityScale": 3.0, "albedo": [0.9, 0.7, 0.5])",
                                                                     rest, camera)),
                              kRes, kRes);
    auto render = [&](Scene& sc, const std::string& sampler, uint32_t spp, uint32_t perThread, uint32_t frames) {
        Properties p = ptProps(spp, "mis", 3, "delta", sampler);
        p.set("pathsPerThread", perThread);
        return renderPathTracer(sc, p, frames, 7);
    };
    for (const char* sampler : {"independent", "sobol"}) {
        const RenderResult one = render(*scene, sampler, 8, 1, 2);
        expectNoTrouble(one.metrics);
        for (uint32_t perThread : {3u, 8u}) {
            const RenderResult r = render(*scene, sampler, 8, perThread, 2);
            expectNoTrouble(r.metrics);
            for (size_t f = 0; f < r.frames.size(); ++f)
                EXPECT_TRUE(r.frames[f].rgba == one.frames[f].rgba)
                    << sampler << ", " << perThread << " paths per thread: frame " << f << " differs from 1 per thread";
            EXPECT_EQ(r.metrics.at("PT.paths"), double(kRes * kRes * 8 * 2));
            EXPECT_EQ(r.metrics.at("PT.collisionsPerPath"), one.metrics.at("PT.collisionsPerPath"));
        }
    }

    if (!gpuDevice()->info().loopLimiter) return;
    auto dense = loadGpuScene(writeScene("schedule_dense.json", sceneJson(boxGrid(), R"("densityScale": 80.0, "albedo": [0.99, 0.99, 0.99])",
                                                                           R"("environment": {"color": [1, 1, 1]})")),
                              kRes, kRes);
    const RenderResult few = render(*dense, "independent", 2, 2, 1);
    EXPECT_EQ(few.metrics.at("PT.cutByDriverLoopLimit"), 0.0) << "2 paths per thread should fit the loop limiter";
    const RenderResult many = render(*dense, "independent", 256, 256, 1);
    std::printf("[ stats    ] dense box: %.0f tentative collisions per path; 256 paths per thread: %.0f of %.0f paths cut by "
                "the loop limiter\n", few.metrics.at("PT.collisionsPerPath"), many.metrics.at("PT.cutByDriverLoopLimit"),
                many.metrics.at("PT.paths"));
    EXPECT_GT(many.metrics.at("PT.cutByDriverLoopLimit"), 0.0) << "the loop limiter's cut must be counted";
    EXPECT_GT(many.metrics.at("PT.truncatedPaths"), 0.0);
    // Automatic (0): within the limit on the dense box (1 path per thread at its collisions per path), 8 on the blob.
    const RenderResult autoDense = render(*dense, "independent", 64, 0, 3);
    EXPECT_EQ(autoDense.metrics.at("PT.cutByDriverLoopLimit"), 0.0) << "automatic pathsPerThread must fit the limiter";
    EXPECT_EQ(autoDense.metrics.at("PT.pathsPerThread"), 1.0);
    EXPECT_EQ(render(*scene, "sobol", 8, 0, 3).metrics.at("PT.pathsPerThread"), 8.0);
}
