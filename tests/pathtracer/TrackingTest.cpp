// TrackingTest: the tracking a shift mapping drives (shaders/volume/Tracking.glsl) against its CPU twin
// (tests/support/CpuTracking.h: the same streams, the majorant walked exactly, NanoGrid's trilinear density), ray by
// ray, on an emissive heterogeneous grid and on the default scene's fog:
// - deltaTrack's event, collision t, null count and product of null probabilities;
// - the emission of each tentative collision (deltaTrackNext) and their sum (deltaTrack);
// - forcedNullTrack over the ghost-merged depth sequence (docs/algorithms.md section 4): from the base's own origin it
//   gives back the base segment exactly (n nulls, the same product, tau_n up to the real collision and tau_{n+1}
//   past it); from an offset origin it matches the twin's count, ratio-tracking product and split.
// Float against double: a decision may flip where a draw lands within rounding of a threshold, so at most 0.5% of
// rays may disagree on a discrete outcome (the counts are printed); continuous values agree to 1e-3 relative.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "CpuTracking.h"
#include "GpuTestEnv.h"
#include "PathTracerScenes.h"
#include "scene/SceneGpu.h"

using namespace ghost;
using namespace ghost::test;
namespace fs = std::filesystem;

namespace {

constexpr uint32_t kStride = 24;  // TrackingTwin.comp

struct Vec4f {
    float x, y, z, w;
};

// A smooth heterogeneous density in [0.05, 0.95] with a smooth emission, over 16^3 voxels.
fs::path emissiveBlob() {
    static fs::path p = writeVdb("tracking_blob.vdb", {"density", "emission"}, 16, [](const std::string& g, int i, int j, int k) {
        if (g == "emission") return 0.5f + 0.4f * std::cos(0.6f * float(i + j));
        return 0.5f + 0.45f * std::sin(0.7f * float(i)) * std::cos(0.5f * float(j)) * std::sin(0.9f * float(k) + 0.3f);
    });
    return p;
}

struct TwinResult {
    uint32_t event = 0, nulls = 0, collisions = 0;
    double t = 0, P_null = 1, emission[3] = {0, 0, 0}, firstEmission = -1;
};

struct ForcedResult {
    uint32_t nulls = 0;
    double P_null = 1, tauToEnd = 0, tauPastEnd = 0;
};

// Tracking.glsl's deltaTrack on the CPU.
TwinResult cpuDeltaTrack(const Volume& vol, const Ray& ray, const CpuRng& stream) {
    CpuMedium medium{&vol};
    CpuMajorant m = medium.majorant();
    CpuMajorantWalk walk(m, ray, std::isinf(ray.tMax) ? 1e30 : double(ray.tMax));
    const VolumeGpuParams p = vol.gpuParams();
    const double albedo[3] = {p.albedo.x, p.albedo.y, p.albedo.z};
    const double aAvg = (albedo[0] + albedo[1] + albedo[2]) / 3.0;
    TwinResult r;
    r.t = ray.tMax;
    for (uint32_t k = 0; k < 100000; ++k) {
        double tau = tauOf(stream.at(2 * k)), t, mu;
        if (!walk.advance(tau, t, mu)) return r;
        r.collisions++;
        const float3 x{float(ray.o.x + t * ray.d.x), float(ray.o.y + t * ray.d.y), float(ray.o.z + t * ray.d.z)};
        const double sigma_t = medium.sigmaT(x);
        if (k == 0) r.firstEmission = 0;
        if (vol.frame().emission) {
            const NanoGrid& g = *vol.frame().emission;
            const float4 i = g.worldToIndex() * float4{x.x, x.y, x.z, 1.f};
            const double Le = double(p.emissionScale) * double(g.sampleTrilinear({i.x, i.y, i.z}));
            const double c[3] = {p.emissionColor.x, p.emissionColor.y, p.emissionColor.z};
            for (int ch = 0; ch < 3; ++ch) {
                const double e = (1.0 - albedo[ch]) * sigma_t / mu * Le * c[ch];
                r.emission[ch] += e;
                if (k == 0 && ch == 0) r.firstEmission = e;
            }
        }
        const double e = stream.at(2 * k + 1);
        const double pAbsorb = (1.0 - aAvg) * sigma_t / mu, pScatter = aAvg * sigma_t / mu;
        if (e < pAbsorb + pScatter) {
            r.event = e < pAbsorb ? 1 : 2;
            r.t = t;
            return r;
        }
        r.nulls++;
        r.P_null *= std::max(1.0 - sigma_t / mu, 1e-7);
    }
    return r;
}

// Tracking.glsl's forcedNullTrack over depthSequence(stream, mergedAt, mergedTau) on the CPU.
ForcedResult cpuForcedNullTrack(const Volume& vol, const Ray& ray, const CpuRng& stream, uint32_t mergedAt, double mergedTau) {
    CpuMedium medium{&vol};
    CpuMajorant m = medium.majorant();
    CpuMajorantWalk walk(m, ray, ray.tMax);
    ForcedResult r;
    for (uint32_t i = 0; i < 100000; ++i) {
        const double tau0 = i == mergedAt ? mergedTau : tauOf(stream.at(2 * (i > mergedAt ? i + 1 : i)));
        double tau = tau0, t, mu;
        if (!walk.advance(tau, t, mu)) {
            r.tauPastEnd = tau, r.tauToEnd = tau0 - tau;
            return r;
        }
        r.nulls++;
        const float3 x{float(ray.o.x + t * ray.d.x), float(ray.o.y + t * ray.d.y), float(ray.o.z + t * ray.d.z)};
        r.P_null *= std::max(1.0 - medium.sigmaT(x) / mu, 1e-7);
    }
    return r;
}

bool close(double a, double b, double rel, double abs = 1e-5) { return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b)) + abs; }

void checkTrackingTwins(const fs::path& sceneFile, uint32_t count, uint32_t seed) {
    SCOPED_TRACE(sceneFile.filename().string());
    auto scene = loadGpuScene(sceneFile, 16, 16);
    const Volume& vol = scene->volumes()[0];
    const Bounds3f b = vol.frame().worldBounds;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.f, 1.f);
    std::vector<Vec4f> rays, offsets;
    std::vector<Ray> cpuRays;
    for (uint32_t i = 0; i < count; ++i) {
        const float3 target = b.pMin + b.diagonal() * float3{u(rng), u(rng), u(rng)};
        const float3 origin = b.centroid() + normalize(float3{u(rng) - 0.5f, u(rng) - 0.5f, u(rng) - 0.5f}) * length(b.diagonal());
        Ray ray{origin, normalize(target - origin), 0.f, i % 3 == 0 ? length(target - origin) : kInf};
        cpuRays.push_back(ray);
        rays.push_back({ray.o.x, ray.o.y, ray.o.z, ray.tMin});
        rays.push_back({ray.d.x, ray.d.y, ray.d.z, ray.tMax});
        const float3 off = origin + float3{u(rng) - 0.5f, u(rng) - 0.5f, u(rng) - 0.5f} * (0.2f * length(b.diagonal()));
        offsets.push_back({off.x, off.y, off.z, 0.f});
    }
    auto kernel = gpu::ComputePipeline::create(
        gpuDevice(), {fs::path(GHOST_SOURCE_DIR) / "tests/pathtracer/kernels/TrackingTwin.comp", {}, {}, true}, "TrackingTwin");
    auto out = outputBuffer(uint64_t(count) * kStride * 4, "twin");
    gpu::ShaderVars vars(kernel);
    scene->gpu()->bind(vars);
    vars["Rays"] = toGpu(rays, "rays");
    vars["Offsets"] = toGpu(offsets, "offsets");
    vars["Out"] = out;
    vars["pc"]["count"] = count;
    vars["pc"]["seed"] = seed;
    auto cmd = gpuDevice()->createCommandList("tracking twin");
    cmd->dispatchThreads(vars, count);
    gpuDevice()->submitAndWait(*cmd);
    const std::vector<float> g = fromGpu<float>(out, size_t(count) * kStride);

    int eventMismatch = 0, forcedMismatch = 0, real = 0, withNulls = 0, offsetNullsDiffer = 0, valueFailures = 0;
    for (uint32_t i = 0; i < count; ++i) {
        const float* o = &g[size_t(i) * kStride];
        const CpuRng stream = CpuRng::create(i, 0, 0, 0, 0, seed).segment(0);
        const TwinResult c = cpuDeltaTrack(vol, cpuRays[i], stream);
        EXPECT_EQ(o[20], 0.f) << "ray " << i << ": a tracking loop was cut short";
        // Per-collision emission sums to deltaTrack's (the same walk, one collision at a time).
        for (int ch = 0; ch < 3; ++ch)
            if (!close(o[8 + ch], o[5 + ch], 1e-5) && ++valueFailures < 5)
                ADD_FAILURE() << "ray " << i << ": emission by collisions " << o[8 + ch] << " vs deltaTrack " << o[5 + ch];
        if (uint32_t(o[0]) != c.event || uint32_t(o[2]) != c.nulls) {
            ++eventMismatch;
            continue;
        }
        real += c.event != 0;
        withNulls += c.nulls > 0;
        bool ok = close(o[3], c.P_null, 1e-3) && close(o[11], c.firstEmission, 1e-3) && (c.event == 0 || close(o[1], c.t, 1e-4, 1e-4));
        for (int ch = 0; ch < 3; ++ch) ok = ok && close(o[5 + ch], c.emission[ch], 1e-3);
        if (!ok && ++valueFailures < 5)
            ADD_FAILURE() << "ray " << i << ": GPU t " << o[1] << " P_null " << o[3] << " emission " << o[5] << " first " << o[11]
                          << " vs CPU t " << c.t << " P_null " << c.P_null << " emission " << c.emission[0] << " first "
                          << c.firstEmission;
        if (c.event == 0) continue;

        // The ghost-merged sequence from the base's own origin is the base segment again.
        const double tau_n = tauOf(stream.at(2 * c.nulls)), tau_n1 = tauOf(stream.at(2 * c.nulls + 2));
        if (uint32_t(o[12]) != c.nulls || !close(o[13], c.P_null, 1e-3) || !close(o[14], tau_n, 1e-3, 1e-4) ||
            !close(o[15], tau_n1, 1e-3, 1e-4)) {
            if (++valueFailures < 5)
                ADD_FAILURE() << "ray " << i << ": same-origin forced track gave " << o[12] << " nulls, P_null " << o[13]
                              << ", split " << o[14] << " + " << o[15] << "; base " << c.nulls << ", " << c.P_null << ", " << tau_n
                              << " + " << tau_n1;
        }
        // From the offset origin: the CPU twin of the same sequence.
        const float3 xr = cpuRays[i].o + cpuRays[i].d * float(c.t);
        const float3 oo{offsets[i].x, offsets[i].y, offsets[i].z};
        const float len = length(xr - oo);
        const Ray off{oo, (xr - oo) / len, 0.f, len};
        const ForcedResult f = cpuForcedNullTrack(vol, off, stream, c.nulls, tau_n + tau_n1);
        if (uint32_t(o[16]) != f.nulls) {
            ++forcedMismatch;
            continue;
        }
        offsetNullsDiffer += f.nulls != c.nulls;
        if ((!close(o[17], f.P_null, 1e-3) || !close(o[18], f.tauToEnd, 1e-3, 1e-4) || !close(o[19], f.tauPastEnd, 1e-3, 1e-4)) &&
            ++valueFailures < 5)
            ADD_FAILURE() << "ray " << i << ": offset forced track P_null " << o[17] << " split " << o[18] << " + " << o[19]
                          << " vs CPU " << f.P_null << " split " << f.tauToEnd << " + " << f.tauPastEnd;
    }
    std::printf("[ stats    ] %u rays: %d real collisions (%d after nulls), offset null counts differ on %d; "
                "discrete mismatches: deltaTrack %d, forced %d\n",
                count, real, withNulls, offsetNullsDiffer, eventMismatch, forcedMismatch);
    EXPECT_EQ(valueFailures, 0);
    EXPECT_LE(eventMismatch, int(count / 200));
    EXPECT_LE(forcedMismatch, int(count / 200));
    // The checks must have exercised what they claim to.
    EXPECT_GT(real, int(count / 5));
    EXPECT_GT(withNulls, int(count / 10));
    EXPECT_GT(offsetNullsDiffer, int(count / 50)) << "offsets too small to change null counts";
}

class TrackingTest : public GpuTest {};

}  // namespace

TEST_F(TrackingTest, EmissiveBlobMatchesItsCpuTwin) {
    const std::string kBox = R"("transform": {"scale": 0.0625, "translate": [-0.46875, -0.46875, -0.46875]})";
    checkTrackingTwins(writeScene("tracking_blob.json",
                                  "{\"camera\": {\"position\": [0, 0, 3], \"target\": [0, 0, 0], \"fovY\": 12},\n"
                                  "\"volumes\": [{\"name\": \"blob\", \"file\": \"" + emissiveBlob().string() + "\", " + kBox +
                                      ", \"densityScale\": 6.0, \"albedo\": [0.8, 0.6, 0.4], \"emissionGrid\": \"emission\","
                                      " \"emissionScale\": 2.0}]}\n"),
                       2048, 11);
}

TEST_F(TrackingTest, DefaultFogMatchesItsCpuTwin) {
    checkTrackingTwins(fs::path(GHOST_SOURCE_DIR) / "scenes/default.json", 2048, 12);
}

// The PathTracer's stochastic lookup (lookup: stochastic; GHOST_STOCHASTIC_LOOKUP) on a grid of independent
// per-voxel noise, where the 8 voxels around a point differ strongly: at 256 random points (some in the background
// outside the active voxels), 1024 draws each. Every draw must lie within the 8 voxels' range (so below any majorant
// of them), and the draws' mean must be the trilinear value: |mean - trilinear| < 5 standard errors at every point
// (a false failure about 256 x 5.7e-7 = 1.5e-4 of the time for normal means) and the z-scores' sum over the points
// below 4 sqrt(256). Choosing a corner with the wrong weights (say 1 - f) would be hundreds of errors off here.
// The same kernel with the grid buffers read through the switch fallback must return the same bits.
TEST_F(TrackingTest, StochasticLookupIsUnbiasedAndBounded) {
    const fs::path vdb = writeVdb("lookup_noise.vdb", {"density"}, 16, [](const std::string&, int i, int j, int k) {
        uint32_t h = uint32_t(i) * 73856093u ^ uint32_t(j) * 19349663u ^ uint32_t(k) * 83492791u;
        h ^= h >> 13, h *= 0x5bd1e995u, h ^= h >> 15;
        return float(h & 0xffffu) / 65535.f;
    });
    const std::string kBox = R"("transform": {"scale": 0.0625, "translate": [-0.46875, -0.46875, -0.46875]})";
    auto scene = loadGpuScene(writeScene("lookup_noise.json", "{\"volumes\": [{\"name\": \"noise\", \"file\": \"" + vdb.string() +
                                                                  "\", " + kBox + ", \"densityScale\": 3.0}]}\n"),
                              16, 16);
    const uint32_t count = 256, draws = 1024, stride = 8;
    std::mt19937 rng(21);
    std::uniform_real_distribution<float> u(-0.55f, 0.55f);  // the box is about [-0.5, 0.5]^3: some points outside
    std::vector<Vec4f> points;
    for (uint32_t i = 0; i < count; ++i) points.push_back({u(rng), u(rng), u(rng), 0.f});
    auto in = toGpu(points, "points");
    // switchGrids: the grid buffers read through NanoVDB.glsl's switch fallback instead of indexing the array.
    auto run = [&](bool switchGrids) {
        std::vector<gpu::ShaderDefine> defines;
        if (switchGrids) defines.push_back({"GHOST_TEST_SWITCH_GRIDS", ""});
        auto kernel = gpu::ComputePipeline::create(
            gpuDevice(), {fs::path(GHOST_SOURCE_DIR) / "tests/pathtracer/kernels/StochasticLookup.comp", defines, {}, true},
            "StochasticLookup");
        auto out = outputBuffer(uint64_t(count) * stride * 4, "lookups");
        gpu::ShaderVars vars(kernel);
        scene->gpu()->bind(vars);
        vars["Points"] = in;
        vars["Out"] = out;
        vars["pc"]["count"] = count;
        vars["pc"]["seed"] = 5u;
        vars["pc"]["draws"] = draws;
        auto cmd = gpuDevice()->createCommandList("stochastic lookup");
        cmd->dispatchThreads(vars, count);
        gpuDevice()->submitAndWait(*cmd);
        return fromGpu<float>(out, size_t(count) * stride);
    };
    const std::vector<float> g = run(false);
    // Both ways of reading a grid buffer (indexed where the device allows it, else the switch) give the same bits.
    EXPECT_TRUE(run(true) == g) << "grid reads through the switch differ from indexed reads";

    double zSum = 0, zMax = 0;
    int varying = 0, failures = 0;
    for (uint32_t i = 0; i < count; ++i) {
        const float* o = &g[size_t(i) * stride];
        const double tri = o[0], mean = o[1], var = std::max(0.0, double(o[2]) - mean * mean);
        EXPECT_GE(o[3], o[5] - 1e-6f) << "point " << i << ": a draw below the 8 voxels' smallest";
        EXPECT_LE(o[4], o[6] + 1e-6f) << "point " << i << ": a draw above the 8 voxels' largest";
        if (var <= 1e-12) {
            EXPECT_NEAR(mean, tri, 1e-5 * (1.0 + tri)) << "point " << i << ": constant draws differ from trilinear";
            continue;
        }
        ++varying;
        const double z = (mean - tri) / std::sqrt(var / (draws - 1));
        zSum += z, zMax = std::max(zMax, std::abs(z));
        if (std::abs(z) >= 5.0 && ++failures < 5)
            ADD_FAILURE() << "point " << i << ": mean of draws " << mean << " vs trilinear " << tri << " (z = " << z << ")";
    }
    std::printf("[ stats    ] stochastic lookup: %d of %u points vary, max |z| %.2f, z sum / sqrt(n) %.2f\n", varying, count,
                zMax, varying ? zSum / std::sqrt(double(varying)) : 0.0);
    EXPECT_GT(varying, int(count / 2)) << "the draws must actually differ at most points";
    EXPECT_LT(std::abs(zSum), 4.0 * std::sqrt(double(std::max(varying, 1))));
}
