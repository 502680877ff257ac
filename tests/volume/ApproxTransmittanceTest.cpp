// ApproxTransmittanceTest: the Baseline's transmittances (shaders/volume/ApproxTransmittance.glsl and the regular
// walk of RegularTracking.glsl) against CPU references on the same pyramid (PyramidCpu.h), ray by ray: T* is
// exp(-sum) of a voxel DDA on any level and copy; T is the exact integral of the trilinear density; T~ is the CPU's
// fixed-step midpoint march and converges to T as the step shrinks; distance samples sit where the optical depth
// reaches their tau with pdf sigma_t* T*, and are distributed so (chi-square, fixed seeds); no walk is ever cut
// short on a shipped scene.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <random>

#include "PyramidCpu.h"
#include "VolumeTestUtil.h"

using namespace ghost;
using namespace ghost::test;

namespace {

struct RaySetup {
    uint32_t starLevel = 1, starCopy = uint32_t(PyramidCopy::Conservative);
    uint32_t tildeLevel = 1, tildeCopy = uint32_t(PyramidCopy::Density);
    uint32_t exactLevel = 0, exactCopy = uint32_t(PyramidCopy::Density);
    float stepVoxels = 1.f;
};

// Per ray: T*, T~, T and the walks that stopped early (ApproxRays.comp).
std::vector<Vec4> gpuTransmittances(const PyramidScene& s, const std::vector<Ray>& rays, const RaySetup& r) {
    auto k = volumeKernel("ApproxRays.comp");
    gpu::ShaderVars vars(k);
    vars["gRays"] = toGpu(packRays(rays), "rays");
    auto out = outputBuffer(rays.size() * sizeof(Vec4), "transmittances");
    vars["gOut"] = out;
    vars["pc"]["count"] = uint32_t(rays.size());
    vars["pc"]["volume"] = 0u;
    vars["pc"]["starLevel"] = r.starLevel;
    vars["pc"]["starCopy"] = r.starCopy;
    vars["pc"]["tildeLevel"] = r.tildeLevel;
    vars["pc"]["tildeCopy"] = r.tildeCopy;
    vars["pc"]["exactLevel"] = r.exactLevel;
    vars["pc"]["exactCopy"] = r.exactCopy;
    vars["pc"]["stepVoxels"] = r.stepVoxels;
    dispatchVolumeKernel(vars, s, uint32_t(rays.size()));
    return fromGpu<Vec4>(out, rays.size());
}

struct GpuSample {
    float t[4], pdf[4], T[4];
    uint32_t escaped, truncated, count, pad;
};

std::vector<GpuSample> gpuDistances(const PyramidScene& s, const std::vector<Ray>& rays, const std::vector<Vec4>& taus,
                                    uint32_t level, PyramidCopy copy, uint32_t perRay, uint32_t seed) {
    const bool fromRng = taus.empty();
    const uint32_t threads = fromRng ? uint32_t(rays.size()) * perRay : uint32_t(rays.size());
    auto k = volumeKernel("DistanceSamples.comp");
    gpu::ShaderVars vars(k);
    vars["gRays"] = toGpu(packRays(rays), "rays");
    vars["gTaus"] = toGpu(fromRng ? std::vector<Vec4>(1) : taus, "taus");
    auto out = outputBuffer(threads * sizeof(GpuSample), "samples");
    vars["gOut"] = out;
    vars["pc"]["threads"] = threads;
    vars["pc"]["volume"] = 0u;
    vars["pc"]["level"] = level;
    vars["pc"]["copy"] = uint32_t(copy);
    vars["pc"]["count"] = 4u;
    vars["pc"]["fromRng"] = fromRng ? 1u : 0u;
    vars["pc"]["perRay"] = perRay;
    vars["pc"]["seed"] = seed;
    dispatchVolumeKernel(vars, s, threads);
    return fromGpu<GpuSample>(out, threads);
}

PyramidScene& blobScene() {
    static PyramidScene s = [] {
        // A smooth blob with a hard-edged slab, 40 x 33 x 27 voxels of 0.05 at a non-zero origin.
        auto vdb = writeBoxVdb("blob.vdb", {-10, 4, -7}, {29, 36, 19}, 0.05f, [](int i, int j, int k) {
            const float x = float(i - 10) / 14.f, y = float(j - 20) / 12.f, z = float(k - 6) / 10.f;
            float d = std::max(0.f, 1.f - (x * x + y * y + z * z)) * (0.6f + 0.4f * std::sin(0.8f * float(i + 2 * j)));
            if (i > 22 && j < 12) d = 0.9f;
            return d;
        });
        return loadPyramidScene(volumeScene("blob.json", vdb, 12.f));
    }();
    return s;
}

CpuPyramid cpuOf(const PyramidScene& s) {
    const Volume& v = s.scene->volumes()[0];
    return cpuPyramid(*v.frame().density, v.desc().densityScale, s.pyramid->levels());
}

std::vector<Ray> volumeRays(const PyramidScene& s, uint32_t count, uint32_t seed) {
    return randomRaysThrough(s.scene->volumes()[0].frame().worldBounds, count, seed);
}

// |T_gpu - exp(-tau_cpu)| within a relative optical-depth tolerance (float sums over a few hundred cells).
void expectTransmittance(const char* what, const std::vector<float>& gpu, const std::vector<double>& tau, double rel) {
    size_t bad = 0, nonTrivial = 0;
    double worst = 0;
    for (size_t i = 0; i < gpu.size(); ++i) {
        const double want = std::exp(-tau[i]);
        // Optical-depth error: relative, plus 1e-4 for float rounding of the crossing points (a ray grazing a
        // voxel edge may give a float-long piece to the neighbour voxel).
        const double tol = (rel * tau[i] + 1e-4) * want + 1e-6;
        nonTrivial += tau[i] > 0.05;
        worst = std::max(worst, std::abs(gpu[i] - want));
        if (!(std::abs(gpu[i] - want) <= tol) && ++bad < 5)
            ADD_FAILURE() << what << ", ray " << i << ": GPU " << gpu[i] << ", CPU exp(-" << tau[i] << ") = " << want;
    }
    EXPECT_EQ(bad, 0u) << what;
    EXPECT_GT(nonTrivial, gpu.size() / 4) << what << ": too few rays cross the medium";
    std::printf("[ stats    ] %s: largest |GPU - CPU| %.2e over %zu rays\n", what, worst, gpu.size());
}

// Runs fn on the blob and the Disney cloud, with the CPU twin and 1024 rays through the volume.
void forBlobAndCloud(uint32_t seed,
                     const std::function<void(PyramidScene&, const CpuPyramid&, const std::vector<Ray>&)>& fn) {
    for (const char* scene : {"blob", "cloud.json"}) {
        SCOPED_TRACE(scene);
        PyramidScene& s = std::string(scene) == "blob" ? blobScene() : shippedPyramidScene(scene);
        fn(s, cpuOf(s), volumeRays(s, 1024, seed));
    }
}

std::vector<float> column(const std::vector<Vec4>& v, int c) {
    std::vector<float> out;
    for (const Vec4& x : v) out.push_back((&x.x)[c]);
    return out;
}

}  // namespace

class ApproxTransmittanceTest : public GpuTest {};

TEST_F(ApproxTransmittanceTest, TStarIsExpOfTheVoxelSumOnEveryLevel) {
    forBlobAndCloud(3, [](PyramidScene& s, const CpuPyramid& cpu, const std::vector<Ray>& rays) {
        for (uint32_t level : {0u, 1u, 2u})
            for (PyramidCopy copy : {PyramidCopy::Density, PyramidCopy::Conservative}) {
                RaySetup r;
                r.starLevel = level, r.starCopy = uint32_t(copy);
                std::vector<Vec4> g = gpuTransmittances(s, rays, r);
                std::vector<double> tau;
                for (const Ray& ray : rays)
                    tau.push_back(
                        cpuDepthNearest(cpu, int(level), copy == PyramidCopy::Conservative, ray, ray.tMin, ray.tMax));
                const std::string what = std::string("T* level ") + std::to_string(level) +
                                         (copy == PyramidCopy::Conservative ? " conservative" : " density");
                expectTransmittance(what.c_str(), column(g, 0), tau, 1e-4);
                for (const Vec4& x : g) EXPECT_EQ(x.w, 0.f) << "truncated walk";
            }
    });
}

TEST_F(ApproxTransmittanceTest, TIsTheExactTransmittanceOfTheTrilinearDensity) {
    forBlobAndCloud(4, [](PyramidScene& s, const CpuPyramid& cpu, const std::vector<Ray>& rays) {
        for (uint32_t level : {0u, 1u}) {
            RaySetup r;
            r.exactLevel = level;
            std::vector<Vec4> g = gpuTransmittances(s, rays, r);
            std::vector<double> tau;
            for (const Ray& ray : rays)
                tau.push_back(cpuDepthTrilinear(cpu, int(level), false, ray, ray.tMin, ray.tMax));
            expectTransmittance(("T (trilinear, exact) level " + std::to_string(level)).c_str(), column(g, 2), tau,
                                1e-4);
        }
    });
}

TEST_F(ApproxTransmittanceTest, TTildeIsTheMidpointMarchAndConvergesToT) {
    PyramidScene& s = blobScene();
    CpuPyramid cpu = cpuOf(s);
    std::vector<Ray> rays = volumeRays(s, 1024, 5);
    // The Baseline's settings (reuse: level 1, 1 voxel; candidate NEE: level 2, 1.5 voxels) and finer steps on level 0.
    const std::pair<uint32_t, float> settings[] = {{1, 1.f},  {2, 1.5f},  {0, 2.f},   {0, 1.f},
                                                   {0, 0.5f}, {0, 0.25f}, {0, 0.125f}};
    std::vector<double> T;
    for (const Ray& ray : rays) T.push_back(std::exp(-cpuDepthTrilinear(cpu, 0, false, ray, ray.tMin, ray.tMax)));
    double lastError = 1e30;
    for (auto [level, step] : settings) {
        RaySetup r;
        r.tildeLevel = level, r.stepVoxels = step;
        std::vector<Vec4> g = gpuTransmittances(s, rays, r);
        std::vector<double> tau;
        for (const Ray& ray : rays) tau.push_back(cpuMarchDepth(cpu, int(level), false, ray, step));
        char what[64];
        std::snprintf(what, sizeof(what), "T~ level %u, step %.3g voxels", level, step);
        expectTransmittance(what, column(g, 1), tau, 1e-4);
        if (level != 0) continue;
        double error = 0;
        for (size_t i = 0; i < rays.size(); ++i) error += std::abs(double(g[i].y) - T[i]) / double(rays.size());
        std::printf("[ stats    ] %s: mean |T~ - T| %.2e\n", what, error);
        EXPECT_LT(error, lastError) << what << ": a smaller step must come closer to T";
        lastError = error;
    }
    EXPECT_LT(lastError, 2e-4) << "T~ at 1/8 voxel steps is not close to the exact T";
}

TEST_F(ApproxTransmittanceTest, DistanceSamplesInvertTheOpticalDepth) {
    PyramidScene& s = blobScene();
    CpuPyramid cpu = cpuOf(s);
    std::vector<Ray> rays = volumeRays(s, 2048, 6);
    std::mt19937 rng(8);
    std::exponential_distribution<float> e(1.f);
    std::vector<Vec4> taus;
    for (size_t i = 0; i < rays.size(); ++i) taus.push_back({e(rng), e(rng), e(rng), 0.1f * e(rng)});
    for (uint32_t level : {0u, 1u}) {
        SCOPED_TRACE("level " + std::to_string(level));
        std::vector<GpuSample> g = gpuDistances(s, rays, taus, level, PyramidCopy::Conservative, 1, 0);
        size_t bad = 0, hits = 0, escapes = 0;
        for (size_t i = 0; i < rays.size(); ++i) {
            const Ray& r = rays[i];
            const double total = cpuDepthNearest(cpu, int(level), true, r, r.tMin, r.tMax);
            EXPECT_EQ(g[i].truncated, 0u);
            EXPECT_EQ(g[i].count, 4u);
            for (int k = 0; k < 4; ++k) {
                const double tau = (&taus[i].x)[k];
                const bool escaped = (g[i].escaped >> k) & 1u;
                std::string why;
                if (escaped) {
                    ++escapes;
                    if (total > tau * (1 + 1e-4) + 1e-5)
                        why = "escaped with optical depth " + std::to_string(total) + " > tau";
                    if (g[i].t[k] != r.tMax) why = "escaped but t != tMax";
                    if (std::abs(g[i].pdf[k] - std::exp(-total)) > 1e-4 * std::exp(-total) + 1e-6)
                        why = "escape probability != T*(tMax)";
                } else {
                    ++hits;
                    const double at = cpuDepthNearest(cpu, int(level), true, r, r.tMin, g[i].t[k]);
                    if (std::abs(at - tau) > 1e-4 * tau + 1e-5) why = "optical depth at t is " + std::to_string(at);
                    // pdf = sigma_t*(t) T*(t): sigma_t* of the voxel the sample fell in (either side of t when t is
                    // on a voxel face).
                    const double sigma = g[i].pdf[k] / g[i].T[k], eps = 1e-5 * std::max(1.f, g[i].t[k]);
                    const double before = cpuSigmaNearest(cpu, int(level), true, r, g[i].t[k] - eps);
                    const double after = cpuSigmaNearest(cpu, int(level), true, r, g[i].t[k] + eps);
                    if (!(sigma > 0) || std::min(std::abs(sigma - before), std::abs(sigma - after)) > 1e-4 * sigma)
                        why = "pdf / T* = " + std::to_string(sigma) + ", sigma_t* " + std::to_string(before) + " / " +
                              std::to_string(after);
                    if (std::abs(g[i].T[k] - std::exp(-tau)) > 1e-6) why = "T*(t) != exp(-tau)";
                }
                if (!why.empty() && ++bad < 6)
                    ADD_FAILURE() << "ray " << i << " sample " << k << " (tau " << tau << "): " << why;
            }
        }
        EXPECT_EQ(bad, 0u);
        EXPECT_GT(hits, rays.size());
        EXPECT_GT(escapes, rays.size() / 2);
    }
}

// Per ray, the samples' u = 1 - exp(-tau(t)) (CPU optical depth at the GPU's t) is uniform on [0, 1 - T*(tMax))
// and escapes have probability T*(tMax): 16 equal bins + the escape bin, chi-square with 16 degrees of freedom,
// per ray and per sample slot (each of the 4 slots of one traversal has the distribution). The optical depths
// come from std::mt19937 (seed 17), so this tests the sampler alone. Critical value at 99.9%: 39.25; 8 rays x 4
// slots, so a correct sampler raises a false alarm somewhere with probability < 3.2% (the run is deterministic).
TEST_F(ApproxTransmittanceTest, DistanceSamplesHaveThePdfSigmaTStarTimesTStar) {
    PyramidScene& s = blobScene();
    CpuPyramid cpu = cpuOf(s);
    std::vector<Ray> candidates = volumeRays(s, 256, 9), rays;
    for (const Ray& r : candidates) {
        const double tau = cpuDepthNearest(cpu, 1, true, r, r.tMin, r.tMax);
        if (tau > 0.3 && tau < 4.0 && rays.size() < 8) rays.push_back(r);
    }
    ASSERT_EQ(rays.size(), 8u);
    const uint32_t perRay = 4096;
    std::mt19937 rng(17);
    std::exponential_distribution<float> e(1.f);
    std::vector<Ray> repeated;
    std::vector<Vec4> taus;
    for (const Ray& r : rays)
        for (uint32_t j = 0; j < perRay; ++j) repeated.push_back(r), taus.push_back({e(rng), e(rng), e(rng), e(rng)});
    std::vector<GpuSample> g = gpuDistances(s, repeated, taus, 1, PyramidCopy::Conservative, 1, 0);
    int rejected = 0;
    double sum = 0;
    for (size_t r = 0; r < rays.size(); ++r) {
        const double total = cpuDepthNearest(cpu, 1, true, rays[r], rays[r].tMin, rays[r].tMax);
        const double pHit = 1 - std::exp(-total);
        for (int slot = 0; slot < 4; ++slot) {
            std::vector<double> observed(17, 0.0);
            for (uint32_t j = 0; j < perRay; ++j) {
                const GpuSample& x = g[r * perRay + j];
                ASSERT_EQ(x.truncated, 0u);
                if ((x.escaped >> slot) & 1u) {
                    observed[16] += 1;
                    continue;
                }
                const double u = 1 - std::exp(-cpuDepthNearest(cpu, 1, true, rays[r], rays[r].tMin, x.t[slot]));
                observed[std::min(15, int(16 * u / pHit))] += 1;
            }
            double chi2 = 0;
            for (int b = 0; b < 17; ++b) {
                const double expected = perRay * (b < 16 ? pHit / 16 : 1 - pHit);
                chi2 += (observed[b] - expected) * (observed[b] - expected) / expected;
            }
            sum += chi2;
            if (chi2 > 39.25) {
                ++rejected;
                ADD_FAILURE() << "ray " << r << " slot " << slot << ": chi-square " << chi2
                              << " (16 dof, 99.9% limit 39.25), "
                              << "escapes " << observed[16] << " of " << perRay << ", expected " << perRay * (1 - pHit);
            }
        }
    }
    EXPECT_EQ(rejected, 0);
    std::printf("[ stats    ] distance samples: mean chi-square %.1f over 32 ray/slot pairs (16 expected)\n", sum / 32);
}

// The rng version draws one exponential per sample, in slot order, from its stream (rng.glsl replayed on the
// CPU): its distances equal those of the tau version for the same optical depths.
TEST_F(ApproxTransmittanceTest, SampledDistancesUseOneDrawPerSample) {
    PyramidScene& s = blobScene();
    std::vector<Ray> rays = volumeRays(s, 512, 10);
    const uint32_t seed = 23;
    auto pcg4d = [](std::array<uint32_t, 4> v) {
        for (auto& x : v) x = x * 1664525u + 1013904223u;
        v[0] += v[1] * v[3], v[1] += v[2] * v[0], v[2] += v[0] * v[1], v[3] += v[1] * v[2];
        for (auto& x : v) x ^= x >> 16u;
        v[0] += v[1] * v[3], v[1] += v[2] * v[0], v[2] += v[0] * v[1], v[3] += v[1] * v[2];
        return v;
    };
    std::vector<Vec4> taus;
    for (uint32_t i = 0; i < rays.size(); ++i) {
        std::array<uint32_t, 4> k = pcg4d({i, i, 0u, 0u});  // rngCreate(uvec2(i, ray = i), 0, 0, 0, seed)
        k = pcg4d({k[0], k[1] ^ seed, k[2] ^ 0x9e3779b9u, k[3] ^ 0x85ebca6bu});
        Vec4 t;
        for (uint32_t c = 0; c < 4; ++c)
            (&t.x)[c] = -std::log(1.f - float(pcg4d({k[0], k[1], k[2], k[3] ^ c})[0] >> 8u) * (1.f / 16777216.f));
        taus.push_back(t);
    }
    std::vector<GpuSample> a = gpuDistances(s, rays, {}, 1, PyramidCopy::Conservative, 1, seed);
    std::vector<GpuSample> b = gpuDistances(s, rays, taus, 1, PyramidCopy::Conservative, 1, 0);
    size_t bad = 0, hits = 0;
    for (size_t i = 0; i < rays.size(); ++i) {
        if (a[i].escaped != b[i].escaped) ++bad;
        for (int k = 0; k < 4; ++k) {
            hits += !((a[i].escaped >> k) & 1u);
            if (std::abs(a[i].t[k] - b[i].t[k]) > 1e-4f * std::max(1.f, std::abs(b[i].t[k])) && ++bad < 5)
                ADD_FAILURE() << "ray " << i << " sample " << k << ": rng t " << a[i].t[k] << ", tau t " << b[i].t[k];
        }
    }
    EXPECT_EQ(bad, 0u);
    EXPECT_GT(hits, rays.size());
}

// No walk stops before the ray's end on any shipped scene with a volume: camera rays (32 x 32) and rays through
// the volume, with the Baseline's settings (T* conservative level 1, 4 distance samples, T~ level 1 step 1 and
// level 2 step 1.5, T at level 0), and every value is finite and in [0, 1].
void expectNoTruncation(const std::string& name) {
    PyramidScene& s = shippedPyramidScene(name);
    std::vector<Ray> rays = volumeRays(s, 1024, 12);
    const Camera& cam = s.scene->camera();
    const float w = float(s.scene->desc().render.width), h = float(s.scene->desc().render.height);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x)
            rays.push_back(cam.primaryRay((float(x) + 0.5f) * w / 32.f, (float(y) + 0.5f) * h / 32.f));
    uint64_t truncations = 0, bad = 0;
    for (RaySetup r : {RaySetup{}, RaySetup{1, 1, 2, 0, 0, 0, 1.5f}}) {
        for (const Vec4& v : gpuTransmittances(s, rays, r)) {
            truncations += uint64_t(v.w);
            for (float T : {v.x, v.y, v.z}) bad += !(T >= 0.f && T <= 1.f);
        }
    }
    for (const GpuSample& x : gpuDistances(s, rays, {}, 1, PyramidCopy::Conservative, 1, 5)) {
        truncations += x.truncated;
        for (int k = 0; k < 4; ++k)
            bad += !std::isfinite(x.pdf[k]) || !(x.T[k] >= 0.f && x.T[k] <= 1.f) || std::isnan(x.t[k]);
    }
    EXPECT_EQ(truncations, 0u) << name;
    EXPECT_EQ(bad, 0u) << name << ": values outside [0, 1] or not finite";
    std::printf("[ stats    ] %s: %zu rays, %llu truncated walks\n", name.c_str(), rays.size(),
                (unsigned long long)truncations);
}

TEST_F(ApproxTransmittanceTest, NoWalkIsCutShortOnTheShippedScenes) {
    for (const char* name : {"default.json", "smoke_plume.json", "fog_animated.json", "cloud_128.json", "cloud.json",
                             "explosion.json", "cornell_smoke.json", "plume.json", "street_smoke.json"})
        expectNoTruncation(name);
}

TEST_F(ApproxTransmittanceTest, NoWalkIsCutShortOnTheLargestCloud) {
    expectNoTruncation("cloud_512.json");
}
