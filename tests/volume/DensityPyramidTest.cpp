// DensityPyramidTest: the Baseline's density pyramid (framework/scene/DensityPyramid*) against its CPU twin
// (PyramidCpu.h): level sizes and table, every level of both copies bit for bit (a procedural grid with odd, even
// and unit sizes, negative and isolated voxels; the dragon fog and the Disney cloud), the conservative copy's
// guarantees (>= the density; wherever the full-resolution trilinear density is non-zero, the nearest conservative
// value of every level is non-zero), level 0 read through NanoVDB when it does not fit, the limit errors, history
// across the frames of an animated volume, memory reports and the shared instance.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "PyramidCpu.h"
#include "VolumeTestUtil.h"
#include "core/Error.h"

using namespace ghost;
using namespace ghost::test;

namespace {

// Sparse blobs, a lone voxel, a negative patch, both corners set; box (-3, 2, 5)..(27, 17, 11): 31 x 16 x 7 voxels.
float proceduralDensity(int i, int j, int k) {
    const float a = std::sin(0.7f * float(i)) * std::cos(0.9f * float(j)) + 0.3f * std::sin(1.3f * float(k));
    if (i == 20 && j == 4 && k == 9) return 2.5f;
    if ((i == -3 && j == 2 && k == 5) || (i == 27 && j == 17 && k == 11)) return 0.7f;  // the box's corners
    if (i < 0 && j < 6) return -0.5f;
    return a > 0.4f ? a : 0.f;
}

PyramidScene& proceduralScene(DensityPyramidOptions options = {}, const std::string& name = "procedural.json") {
    static std::map<std::string, PyramidScene> cache;
    auto it = cache.find(name);
    if (it != cache.end()) return it->second;
    auto vdb = writeBoxVdb("procedural.vdb", {-3, 2, 5}, {27, 17, 11}, 0.1f, proceduralDensity);
    return cache.emplace(name, loadPyramidScene(volumeScene(name, vdb, 3.f), options)).first->second;
}

std::filesystem::path dragonScene() {
    return writeSceneFile("dragon.json", R"({"volumes": [{"name": "dragon", "file": ")" +
                                             std::string(GHOST_SHARED_DIR) +
                                             R"(/assets/vdb/vpt_dragon_fog.vdb", "densityScale": 20.0}]})");
}

const NanoGrid& densityOf(const PyramidScene& s) {
    return *s.scene->volumes()[0].frame().density;
}

// Every level of both copies equals the CPU build, bit for bit.
void expectLevelsMatchCpu(const PyramidScene& s, const NanoGrid& grid, PyramidCopy densityCopy = PyramidCopy::Density) {
    const DensityPyramid& p = *s.pyramid;
    const PyramidLayout& layout = densityCopy == PyramidCopy::PreviousDensity ? p.previousLayout() : p.layout();
    const PyramidVolume& v = layout.volumes[0];
    CpuPyramid cpu = cpuPyramid(grid, 1.f, p.levels());
    ASSERT_EQ(v.levels.size(), cpu.levels.size());
    for (uint32_t k = v.denseFrom; k < v.levels.size(); ++k) {
        SCOPED_TRACE("level " + std::to_string(k));
        EXPECT_EQ(v.levels[k].dims, cpu.levels[k].dims);
        const std::vector<PyramidCopy> copies = densityCopy == PyramidCopy::PreviousDensity
                                                    ? std::vector{densityCopy}
                                                    : std::vector{densityCopy, PyramidCopy::Conservative};
        for (PyramidCopy copy : copies) {
            const std::vector<float> gpu = readLevel(p, copy, 0, k);
            const std::vector<float>& ref =
                copy == PyramidCopy::Conservative ? cpu.levels[k].conservative : cpu.levels[k].density;
            ASSERT_EQ(gpu.size(), ref.size());
            size_t differ = 0, nonZero = 0;
            for (size_t i = 0; i < gpu.size(); ++i) {
                differ += std::memcmp(&gpu[i], &ref[i], 4) != 0;
                nonZero += ref[i] != 0.f;
            }
            EXPECT_EQ(differ, 0u) << (copy == PyramidCopy::Conservative ? "conservative" : "density") << ": " << differ
                                  << " of " << gpu.size() << " voxels differ";
            EXPECT_GT(nonZero, 0u);
        }
    }
}

// Looks up `points` (world) in level `level` of `copy` on the GPU: nearest, trilinear, sigma_t.
std::vector<Vec4> gpuLookup(const PyramidScene& s, const std::vector<float3>& points, uint32_t level,
                            PyramidCopy copy) {
    std::vector<Vec4> in;
    for (float3 p : points) in.push_back({p.x, p.y, p.z, 0});
    auto k = volumeKernel("PyramidLookup.comp");
    gpu::ShaderVars vars(k);
    vars["gPoints"] = toGpu(in, "points");
    auto out = outputBuffer(points.size() * sizeof(Vec4), "lookups");
    vars["gOut"] = out;
    vars["pc"]["count"] = uint32_t(points.size());
    vars["pc"]["volume"] = 0u;
    vars["pc"]["level"] = level;
    vars["pc"]["copy"] = uint32_t(copy);
    dispatchVolumeKernel(vars, s, uint32_t(points.size()));
    return fromGpu<Vec4>(out, points.size());
}

// The world positions of every voxel centre of a CPU level (a sample of them when there are many).
std::vector<float3> voxelCentres(const CpuPyramid& cpu, int level, std::vector<int3>& cells, size_t most = 20000) {
    const CpuLevel& l = cpu.levels[size_t(level)];
    const float4x4 toWorld = cpu.worldToIndex.inverse();
    std::vector<float3> out;
    const uint64_t n = uint64_t(l.dims.x) * l.dims.y * l.dims.z, stride = std::max<uint64_t>(1, n / most);
    for (uint64_t i = 0; i < n; i += stride) {
        int3 c{int(i % l.dims.x), int((i / l.dims.x) % l.dims.y), int(i / (uint64_t(l.dims.x) * l.dims.y))};
        float3 idx = l.origin + float3{float(c.x), float(c.y), float(c.z)} * l.scale;
        float4 w = toWorld * float4{idx.x, idx.y, idx.z, 1.f};
        out.push_back(w.xyz());
        cells.push_back(c);
    }
    return out;
}

// GPU nearest lookups at voxel centres equal the CPU level's values exactly.
void expectLookupsMatch(const PyramidScene& s, const CpuPyramid& cpu, uint32_t level, PyramidCopy copy) {
    std::vector<int3> cells;
    std::vector<float3> points = voxelCentres(cpu, int(level), cells);
    std::vector<Vec4> got = gpuLookup(s, points, level, copy);
    const bool conservative = copy == PyramidCopy::Conservative;
    size_t bad = 0, nonZero = 0;
    for (size_t i = 0; i < points.size(); ++i) {
        const float want = cpu.levels[level].value(conservative, cells[i]);
        nonZero += want != 0.f;
        if (got[i].x != want && ++bad < 5)
            ADD_FAILURE() << "level " << level << " voxel (" << cells[i].x << "," << cells[i].y << "," << cells[i].z
                          << "): GPU " << got[i].x << ", CPU " << want;
    }
    EXPECT_EQ(bad, 0u);
    EXPECT_GT(nonZero, 0u);
}

}  // namespace

class DensityPyramidTest : public GpuTest {};

TEST_F(DensityPyramidTest, LayoutFollowsTheLevelRule) {
    EXPECT_EQ(pyramidNextSize(70), 35u);
    EXPECT_EQ(pyramidNextSize(35), 17u);
    EXPECT_EQ(pyramidNextSize(2), 1u);
    EXPECT_EQ(pyramidNextSize(1), 1u);
    PyramidScene& s = proceduralScene();
    const PyramidLayout& l = s.pyramid->layout();
    ASSERT_EQ(l.volumes.size(), 1u);
    const PyramidVolume& v = l.volumes[0];
    // The 31 x 16 x 7 box grown by a voxel: 33 x 18 x 9 -> 16 x 9 x 4 -> 8 x 4 x 2 -> 4 x 2 x 1 (4 levels by default).
    const int3 want[] = {{33, 18, 9}, {16, 9, 4}, {8, 4, 2}, {4, 2, 1}};
    ASSERT_EQ(v.levels.size(), 4u);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(v.levels[k].dims, want[k]) << "level " << k;
    EXPECT_EQ(v.indexMin, (int3{-4, 1, 4}));
    EXPECT_FLOAT_EQ(v.levels[1].scale.x, 33.f / 16.f);
    EXPECT_FLOAT_EQ(v.levels[1].origin.x, -4.f - 0.5f + 0.5f * 33.f / 16.f);
    EXPECT_FLOAT_EQ(v.levels[0].voxelWorld, 0.1f);
    EXPECT_NEAR(v.levels[2].voxelWorld, 0.1f * (33.f / 8.f + 18.f / 4.f + 9.f / 2.f) / 3.f, 1e-6f);
    // Levels back to back after the table, the same offsets in the conservative buffer less the table.
    const uint64_t table = kPyramidHeaderWords + kPyramidVolumeWords;
    EXPECT_EQ(v.levels[0].densityOffset, table);
    EXPECT_EQ(v.levels[0].conservativeOffset, 0u);
    for (int k = 1; k < 4; ++k)
        EXPECT_EQ(v.levels[k].densityOffset, v.levels[k - 1].densityOffset + v.levels[k - 1].voxelCount());
    EXPECT_EQ(l.densityWords, l.conservativeWords + table);
    const std::vector<uint32_t> t = l.table();
    EXPECT_EQ(t[0], 1u);
    EXPECT_EQ(t[1], kPyramidVolumeWords);
    EXPECT_EQ(t[kPyramidHeaderWords + 16], 4u);                            // levelCount
    EXPECT_EQ(t[kPyramidHeaderWords + 20 + kPyramidLevelWords + 8], 16u);  // level 1 dims.x
    // A level count outside 1..8 names the field.
    try {
        planDensityPyramid({}, 9, 1 << 20, "limit", "scene 'x'");
        ADD_FAILURE() << "no error for 9 levels";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("levels must be 1 to 8, got 9"), std::string::npos) << e.what();
    }
}

TEST_F(DensityPyramidTest, LevelsMatchTheCpuBuildOnAProceduralGrid) {
    DensityPyramidOptions o;
    o.levels = 6;  // down to 1 x 1 x 1 (the last levels copy unit axes)
    PyramidScene& s = proceduralScene(o, "procedural6.json");
    EXPECT_EQ(s.pyramid->layout().volumes[0].levels.back().dims, (int3{1, 1, 1}));
    expectLevelsMatchCpu(s, densityOf(s));
}

TEST_F(DensityPyramidTest, LevelsMatchTheCpuBuildOnRealAssets) {
    {
        SCOPED_TRACE("dragon fog");
        PyramidScene s = loadPyramidScene(dragonScene());
        expectLevelsMatchCpu(s, densityOf(s));
    }
    {
        SCOPED_TRACE("Disney cloud");
        PyramidScene& s = shippedPyramidScene("cloud.json");
        expectLevelsMatchCpu(s, densityOf(s));
    }
}

TEST_F(DensityPyramidTest, ConservativeCopyCoversTheDensity) {
    PyramidScene s = loadPyramidScene(dragonScene());
    const NanoGrid& g = densityOf(s);
    CpuPyramid cpu = cpuPyramid(g, 1.f, s.pyramid->levels());
    // The CPU build equals the GPU one (previous test), so its guarantees are the GPU's; checked on the GPU below.
    for (size_t k = 0; k < cpu.levels.size(); ++k) {
        const CpuLevel& l = cpu.levels[k];
        size_t below = 0;
        for (size_t i = 0; i < l.density.size(); ++i) below += l.conservative[i] < l.density[i];
        EXPECT_EQ(below, 0u) << "level " << k << ": conservative < density";
    }
    // Level 0: every empty voxel next to density is filled.
    const CpuLevel& l0 = cpu.levels[0];
    size_t unfilled = 0, filled = 0;
    for (int z = 0; z < l0.dims.z; ++z)
        for (int y = 0; y < l0.dims.y; ++y)
            for (int x = 0; x < l0.dims.x; ++x) {
                bool near = false;
                for (int d = 0; d < 27; ++d)
                    near |= l0.value(false, {x + d % 3 - 1, y + (d / 3) % 3 - 1, z + d / 9 - 1}) > 0.f;
                if (!near || l0.value(false, {x, y, z}) > 0.f) continue;
                filled += l0.value(true, {x, y, z}) > 0.f;
                unfilled += l0.value(true, {x, y, z}) == 0.f;
            }
    EXPECT_EQ(unfilled, 0u);
    EXPECT_GT(filled, 100u);
    // Wherever the full-resolution trilinear density is non-zero, each level's nearest conservative value is
    // non-zero (on the GPU); the plain average is zero at some of those points (so the test can fail).
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(0.f, 1.f);
    const float4x4 toWorld = g.worldToIndex().inverse();
    std::vector<float3> points;
    while (points.size() < 20000) {
        float3 idx = l0.origin + float3{u(rng) * l0.dims.x, u(rng) * l0.dims.y, u(rng) * l0.dims.z} - float3{1, 1, 1};
        double uu[3] = {idx.x - l0.origin.x, idx.y - l0.origin.y, idx.z - l0.origin.z};
        if (l0.trilinear(false, uu) <= 0.0) continue;
        points.push_back((toWorld * float4{idx.x, idx.y, idx.z, 1.f}).xyz());
    }
    for (uint32_t k = 1; k < s.pyramid->levels(); ++k) {
        std::vector<Vec4> cons = gpuLookup(s, points, k, PyramidCopy::Conservative);
        std::vector<Vec4> plain = gpuLookup(s, points, k, PyramidCopy::Density);
        size_t zeroCons = 0, zeroPlain = 0;
        for (size_t i = 0; i < points.size(); ++i) zeroCons += cons[i].x == 0.f, zeroPlain += plain[i].x == 0.f;
        EXPECT_EQ(zeroCons, 0u) << "level " << k << ": conservative lookups of zero where the density is not";
        EXPECT_GT(zeroPlain, 0u) << "level " << k << ": the plain average never vanishes here (test too weak)";
        std::printf(
            "[ stats    ] level %u: nearest value 0 at %zu (plain average) and %zu (conservative) of %zu points "
            "with density\n",
            k, zeroPlain, zeroCons, points.size());
    }
}

TEST_F(DensityPyramidTest, ShadersReadEveryLevelAndCopy) {
    PyramidScene& s = proceduralScene();
    CpuPyramid cpu = cpuPyramid(densityOf(s), 3.f, s.pyramid->levels());
    for (uint32_t k = 0; k < s.pyramid->levels(); ++k) {
        SCOPED_TRACE("level " + std::to_string(k));
        for (PyramidCopy c : {PyramidCopy::Density, PyramidCopy::Conservative, PyramidCopy::PreviousDensity})
            expectLookupsMatch(s, cpu, k, c);
    }
    // sigma_t = densityScale * trilinear value.
    std::vector<int3> cells;
    std::vector<float3> pts = voxelCentres(cpu, 0, cells, 500);
    for (float3& p : pts) p += float3{0.013f, -0.021f, 0.017f};
    std::vector<Vec4> got = gpuLookup(s, pts, 0, PyramidCopy::Density);
    for (size_t i = 0; i < pts.size(); ++i) EXPECT_NEAR(got[i].z, 3.f * got[i].y, 1e-5f * (1.f + got[i].z));
}

TEST_F(DensityPyramidTest, Level0StaysInNanoVdbWhenItDoesNotFit) {
    PyramidScene dense = loadPyramidScene(dragonScene());
    const uint64_t all = 4 * dense.pyramid->layout().densityWords;
    const uint64_t level0 = 4 * dense.pyramid->layout().volumes[0].levels[0].voxelCount();
    DensityPyramidOptions o;
    o.maxBindingBytes = all - level0 / 2;  // levels 1.. fit, level 0 does not
    PyramidScene s = loadPyramidScene(dragonScene(), o);
    const PyramidVolume& v = s.pyramid->layout().volumes[0];
    EXPECT_EQ(v.denseFrom, 1u);
    EXPECT_FALSE(v.levels[0].dense);
    EXPECT_LT(4 * s.pyramid->layout().densityWords, o.maxBindingBytes);
    // Level 1 is then built straight from NanoVDB and still equals the CPU build; level 0 reads NanoVDB (the
    // conservative copy filled on the fly) and equals the CPU level 0.
    expectLevelsMatchCpu(s, densityOf(s));
    CpuPyramid cpu = cpuPyramid(densityOf(s), 20.f, s.pyramid->levels());
    expectLookupsMatch(s, cpu, 0, PyramidCopy::Density);
    expectLookupsMatch(s, cpu, 0, PyramidCopy::Conservative);
}

TEST_F(DensityPyramidTest, RefusesWhatDoesNotFitWithAClearMessage) {
    DensityPyramidOptions o;
    o.maxBindingBytes = 4096;
    try {
        loadPyramidScene(dragonScene(), o);
        ADD_FAILURE() << "no error for a 4 KiB limit";
    } catch (const Error& e) {
        const std::string m = e.what();
        for (const char* part :
             {"dragon.json", "density pyramid", "volumes[0] 'dragon'", "72x51x33", "maxBindingBytes", "MiB"})
            EXPECT_NE(m.find(part), std::string::npos) << "'" << part << "' missing from: " << m;
    }
    // An animated volume must keep level 0 dense (temporal reuse reads the previous frame's).
    PyramidScene fire = loadPyramidScene(shippedScene("explosion.json"));
    o.maxBindingBytes = 4 * fire.pyramid->layout().densityWords - 4;
    try {
        loadPyramidScene(shippedScene("explosion.json"), o);
        ADD_FAILURE() << "no error for an animated volume over the limit";
    } catch (const Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("animated"), std::string::npos) << m;
        EXPECT_NE(m.find("volumes[0] 'fire'"), std::string::npos) << m;
    }
}

TEST_F(DensityPyramidTest, AnimatedVolumeKeepsThePreviousFrame) {
    PyramidScene s = loadPyramidScene(shippedScene("explosion.json"));
    const Volume& vol = s.scene->volumes()[0];
    ASSERT_TRUE(vol.animated());
    std::shared_ptr<const VolumeFrame> first = vol.framePtr();
    EXPECT_EQ(s.pyramid->historyBytes(), 0u) << "no history before the first frame change";
    EXPECT_EQ(s.pyramid->buffer(PyramidCopy::PreviousDensity), s.pyramid->buffer(PyramidCopy::Density));
    // The same rendered frame again: nothing happens.
    auto cmd = gpuDevice()->createCommandList("again");
    EXPECT_FALSE(s.pyramid->update(*cmd, 0));
    // Next volume frame (24 fps) at rendered frame 1.
    EXPECT_TRUE(advance(s, 1.5 / 24.0, 1));
    std::shared_ptr<const VolumeFrame> second = vol.framePtr();
    ASSERT_NE(first->frame, second->frame);
    EXPECT_NE(s.pyramid->buffer(PyramidCopy::PreviousDensity), s.pyramid->buffer(PyramidCopy::Density));
    EXPECT_GT(s.pyramid->historyBytes(), 0u);
    EXPECT_NE(s.pyramid->previousLayout().volumes[0].levels[0].dims, s.pyramid->layout().volumes[0].levels[0].dims)
        << "the fire grows from frame to frame; the previous layout must be its own";
    {
        SCOPED_TRACE("current = frame " + std::to_string(second->frame));
        expectLevelsMatchCpu(s, *second->density);
    }
    {
        SCOPED_TRACE("previous = frame " + std::to_string(first->frame));
        expectLevelsMatchCpu(s, *first->density, PyramidCopy::PreviousDensity);
        CpuPyramid old = cpuPyramid(*first->density, 60.f, s.pyramid->levels());
        for (uint32_t k = 0; k < 3; ++k) expectLookupsMatch(s, old, k, PyramidCopy::PreviousDensity);
    }
    // A rendered frame with the same volume frame: the previous frame saw these grids.
    EXPECT_FALSE(advance(s, 1.6 / 24.0, 2));
    EXPECT_EQ(s.pyramid->buffer(PyramidCopy::PreviousDensity), s.pyramid->buffer(PyramidCopy::Density));
    // And the next change builds into the other buffer again, keeping this one as history.
    gpu::BufferPtr before = s.pyramid->buffer(PyramidCopy::Density);
    EXPECT_TRUE(advance(s, 2.5 / 24.0, 3));
    EXPECT_EQ(s.pyramid->buffer(PyramidCopy::PreviousDensity), before);
    expectLevelsMatchCpu(s, *second->density, PyramidCopy::PreviousDensity);
    const auto m = s.pyramid->metrics();
    EXPECT_EQ(m.at("pyramidBuilds"), 3.0);
    EXPECT_EQ(m.at("pyramidHistoryBytes"), double(s.pyramid->historyBytes()));
}

TEST_F(DensityPyramidTest, StaticSceneHoldsNoHistoryAndReportsItsMemory) {
    PyramidScene& s = shippedPyramidScene("cloud.json");
    for (uint64_t f = 1; f < 4; ++f) EXPECT_FALSE(advance(s, double(f) / 30.0, f));
    EXPECT_EQ(s.pyramid->historyBytes(), 0u);
    EXPECT_EQ(s.pyramid->buffer(PyramidCopy::PreviousDensity), s.pyramid->buffer(PyramidCopy::Density));
    const PyramidLayout& l = s.pyramid->layout();
    EXPECT_EQ(s.pyramid->bytes(), 4 * (l.densityWords + l.conservativeWords));
    const auto m = s.pyramid->metrics();
    EXPECT_EQ(m.at("pyramidBytes"), double(s.pyramid->bytes()));
    EXPECT_EQ(m.at("pyramidHistoryBytes"), 0.0);
    std::printf("[ stats    ] Disney cloud (126x86x154): pyramid %.2f MiB, history %.2f MiB\n",
                double(s.pyramid->bytes()) / (1 << 20), double(s.pyramid->historyBytes()) / (1 << 20));
}

TEST_F(DensityPyramidTest, PassesShareOneInstancePerScene) {
    PyramidScene& s = proceduralScene();
    auto a = DensityPyramid::shared(gpuDevice(), *s.gpu, 3);
    auto b = DensityPyramid::shared(gpuDevice(), *s.gpu, 5);
    EXPECT_EQ(a, b);
    EXPECT_EQ(a->levels(), 5u);
    auto cmd = gpuDevice()->createCommandList("shared");
    EXPECT_TRUE(a->update(*cmd, 7));
    EXPECT_FALSE(b->update(*cmd, 7)) << "a second pass in the same frame rebuilds nothing";
    gpuDevice()->submitAndWait(*cmd);
    EXPECT_EQ(a->layout().volumes[0].levels.size(), 5u);
}
