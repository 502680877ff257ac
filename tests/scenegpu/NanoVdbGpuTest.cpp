// NanoVdbGpuTest: NanoVDB lookups on the GPU (shaders/volume/NanoVDB.glsl, Volume.glsl) equal the CPU's
// (NanoGrid::value / sampleTrilinear through nanovdb::ReadAccessor) at random points of the real assets: the
// Disney cloud and an EmberGen fire frame (flames and blackbody temperature), plus an animated volume after its
// frame changes (SceneGpu::update re-uploads the grids).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "SceneGpuTestUtil.h"
#include "scene/Blackbody.h"

using namespace ghost;
using namespace ghost::test;

namespace {

struct Lookups {
    std::vector<float3> index, world;
    std::vector<Vec4> results;  // 2 per point
};

// Random index-space points over the grid's active box (widened by 2 voxels) and world points over its bounds.
Lookups lookupOnGpu(const GpuScene& s, uint32_t volume, uint32_t slot, const NanoGrid& grid, uint32_t count, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.f, 1.f);
    Lookups l;
    const int3 lo = grid.indexMin(), hi = grid.indexMax();
    const Bounds3f wb = s.scene->volumes()[volume].frame().worldBounds;
    std::vector<Vec4> ip, wp;
    for (uint32_t i = 0; i < count; ++i) {
        float3 p{float(lo.x - 2) + u(rng) * float(hi.x - lo.x + 4), float(lo.y - 2) + u(rng) * float(hi.y - lo.y + 4),
                 float(lo.z - 2) + u(rng) * float(hi.z - lo.z + 4)};
        if (i % 8 == 0) p = {std::round(p.x), std::round(p.y), std::round(p.z)};  // exactly on voxel centres too
        float3 w = wb.pMin + wb.diagonal() * float3{u(rng), u(rng), u(rng)};
        l.index.push_back(p), l.world.push_back(w);
        ip.push_back({p.x, p.y, p.z, 0}), wp.push_back({w.x, w.y, w.z, 0});
    }
    auto k = sceneTestKernel("NanoLookup.comp");
    gpu::ShaderVars vars(k);
    vars["gPoints"] = toGpu(ip, "points");
    vars["gWorld"] = toGpu(wp, "world");
    auto out = outputBuffer(count * 2 * sizeof(Vec4), "results");
    vars["gResults"] = out;
    vars["pc"]["count"] = count;
    vars["pc"]["slot"] = slot;
    vars["pc"]["volume"] = volume;
    dispatchWithScene(vars, *s.gpu, count);
    l.results = fromGpu<Vec4>(out, count * 2);
    return l;
}

float3 toIndex(const NanoGrid& g, float3 w) {
    float4 p = g.worldToIndex() * float4{w.x, w.y, w.z, 1.f};
    return {p.x, p.y, p.z};
}

// Index-space lookups must be bit-exact for voxel values and agree to float rounding for trilinear; world-space
// lookups to the rounding of the transform.
void expectDensityMatches(const GpuScene& s, uint32_t volume, uint32_t slot, const NanoGrid& grid, uint32_t seed) {
    const uint32_t n = 4096;
    Lookups l = lookupOnGpu(s, volume, slot, grid, n, seed);
    const float vmax = std::max(std::fabs(grid.maxValue()), 1e-6f);
    const NanoGrid& density = *s.scene->volumes()[volume].frame().density;
    const float dmax = std::max(std::fabs(density.maxValue()), 1e-6f);
    const float densityScale = s.scene->volumes()[volume].desc().densityScale;
    int nonZero = 0, nonZeroWorld = 0, bad = 0, badWorld = 0;
    for (uint32_t i = 0; i < n; ++i) {
        const float3 p = l.index[i];
        const int3 ijk{int(std::floor(p.x + 0.5f)), int(std::floor(p.y + 0.5f)), int(std::floor(p.z + 0.5f))};
        const float exact = grid.value(ijk), tri = grid.sampleTrilinear(p);
        const Vec4& r = l.results[2 * i];
        nonZero += exact != 0.f;
        if (r.x != exact || r.y != exact || std::fabs(r.z - tri) > 1e-5f * vmax) {
            if (++bad < 5) ADD_FAILURE() << "index point " << i << " (" << p.x << ", " << p.y << ", " << p.z << "): GPU value "
                                         << r.x << " nearest " << r.y << " trilinear " << r.z << ", CPU " << exact << " / " << tri;
        }
        // World space goes through the volume's density grid, whichever slot is under test.
        const float world = density.sampleTrilinear(toIndex(density, l.world[i]));
        nonZeroWorld += world > 0.f;
        if (std::fabs(r.w - world) > 2e-3f * dmax) {
            if (++badWorld < 5) ADD_FAILURE() << "world point " << i << ": GPU " << r.w << ", CPU " << world;
        }
        // sigma_t = densityScale * density at the same world point.
        EXPECT_NEAR(l.results[2 * i + 1].x, densityScale * r.w, 1e-5f * densityScale * dmax) << "sigma_t at world point " << i;
    }
    EXPECT_EQ(bad, 0);
    EXPECT_EQ(badWorld, 0);
    // The comparison means something only when the points reach into the medium.
    EXPECT_GT(nonZero, int(n / 20)) << "too few index points inside the grid '" << grid.name() << "'";
    EXPECT_GT(nonZeroWorld, int(n / 20)) << "too few world points inside the density grid";
}

}  // namespace

class NanoVdbGpu : public GpuTest {};

TEST_F(NanoVdbGpu, DisneyCloudLookupsEqualTheCpu) {
    GpuScene& s = gpuScene(shippedScene("cloud.json"));
    const VolumeFrame& f = s.scene->volumes()[0].frame();
    ASSERT_TRUE(f.density);
    expectDensityMatches(s, 0, 0, *f.density, 11);
}

TEST_F(NanoVdbGpu, EmberGenFireFlamesAndBlackbodyEmissionEqualTheCpu) {
    auto file = writeSceneFile("fire.json", R"({"volumes": [{"name": "fire",
        "file": "${SHARED}/assets/vdb/embergen_fire_a_50.vdb", "densityGrid": "flames", "temperatureGrid": "temperature",
        "densityScale": 60.0, "emissionScale": 2.0, "temperatureScale": 1500.0, "temperatureOffset": 500.0,
        "transform": {"scale": 0.02, "rotateDegrees": [-90.0, 0.0, 0.0]}}]})");
    GpuScene& s = gpuScene(file);
    const Volume& vol = s.scene->volumes()[0];
    const VolumeFrame& f = vol.frame();
    ASSERT_TRUE(f.density && f.temperature);
    expectDensityMatches(s, 0, 0, *f.density, 21);
    expectDensityMatches(s, 0, 1, *f.temperature, 22);  // slot 1: the temperature grid

    // Emission: emissionScale * blackbody(offset + scale * temperature) from the GPU table vs Planck on the CPU.
    Lookups l = lookupOnGpu(s, 0, 1, *f.temperature, 2048, 23);
    int emitting = 0;
    float maxLe = 0;
    for (const Vec4& r : l.results) maxLe = std::max(maxLe, std::max(r.y, std::max(r.z, r.w)));
    for (uint32_t i = 0; i < 2048; ++i) {
        const float T = f.temperature->sampleTrilinear(toIndex(*f.temperature, l.world[i]));
        const float3 le = blackbodyRadiance(500.f + 1500.f * T) * 2.f;
        const Vec4& r = l.results[2 * i + 1];
        emitting += le.x > 0.f;
        for (int c = 0; c < 3; ++c) {
            const float got = c == 0 ? r.y : (c == 1 ? r.z : r.w);
            EXPECT_NEAR(got, le[c], 0.02f * le[c] + 1e-4f * maxLe) << "emission channel " << c << " at world point " << i
                                                                     << " (T value " << T << ")";
        }
    }
    EXPECT_GT(emitting, 2048 / 50) << "too few points in the fire";
}

TEST_F(NanoVdbGpu, AnimatedVolumeIsReuploadedWhenItsFrameChanges) {
    GpuScene& s = gpuScene(shippedScene("fog_animated.json"));
    Volume& vol = s.scene->volumes()[0];
    ASSERT_TRUE(vol.animated());
    auto before = s.gpu->gridBuffer(0);
    const int frameBefore = vol.frame().frame;
    SceneChanges c = s.scene->update(2.5 / 24.0, 1);  // frame 2 of the sequence
    ASSERT_EQ(c.volumes.size(), 1u);
    s.gpu->update(c);
    EXPECT_NE(vol.frame().frame, frameBefore);
    EXPECT_NE(s.gpu->gridBuffer(0), before) << "the grid buffer was not replaced";
    expectDensityMatches(s, 0, 0, *vol.frame().density, 31);
}
