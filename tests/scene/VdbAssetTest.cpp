// VdbAssetTest: every shared VDB asset loads with the grid names, active voxel counts and bounds its file holds
// (read independently with OpenVDB here); NanoVDB lookups on the CPU equal OpenVDB lookups at random points; the
// majorant grid bounds the trilinear density everywhere and equals the brute-force widened maximum per cell.
#include <gtest/gtest.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/Interpolation.h>

#include <map>
#include <random>

#include "TestUtil.h"
#include "scene/VdbFile.h"

using namespace ghost;
using namespace ghost::test;
namespace fs = std::filesystem;

namespace {

struct Asset {
    std::string file;  // under shared/assets/vdb
    std::vector<std::string> grids;
    uint32_t version;
};

const std::vector<Asset>& assets() {
    static const std::vector<Asset> kAssets = [] {
        std::vector<Asset> a = {{"wdas_cloud_sixteenth.vdb", {"density"}, 223},
                                {"embergen_fire_a_50.vdb", {"flames", "temperature"}, 224},
                                {"vpt_dragon_fog.vdb", {"density"}, 224}};
        for (int f = 24; f <= 31; ++f)
            a.push_back({"embergen_fire_seq/embergen_fire_a_" + std::to_string(f) + ".vdb", {"flames", "temperature"}, 224});
        return a;
    }();
    return kAssets;
}

// Each file is read once per test program (loader and OpenVDB both), then shared by the tests.
struct Loaded {
    VdbLoadResult result;  // majorant built from the first grid
    std::map<std::string, openvdb::FloatGrid::Ptr> reference;
    uint32_t fileVersion = 0;
    std::vector<std::string> fileGridNames;
};

const Loaded& load(const Asset& a) {
    static std::map<std::string, Loaded> cache;
    auto it = cache.find(a.file);
    if (it != cache.end()) return it->second;
    openvdb::initialize();
    Loaded l;
    VdbLoadOptions o;
    o.majorantGrid = a.grids[0];
    o.majorantBrickSize = 8;
    const fs::path path = sharedAsset("vdb/" + a.file);
    l.result = loadVdbGrids(path, a.grids, o);
    openvdb::io::File file(path.string());
    file.open();
    l.fileVersion = file.fileVersion();
    for (auto n = file.beginName(); n != file.endName(); ++n) l.fileGridNames.push_back(n.gridName());
    for (const auto& g : a.grids) l.reference[g] = openvdb::gridPtrCast<openvdb::FloatGrid>(file.readGrid(g));
    file.close();
    return cache.emplace(a.file, std::move(l)).first->second;
}

}  // namespace

TEST(VdbAssets, GridNamesCountsAndBoundsMatchTheFile) {
    for (const Asset& a : assets()) {
        SCOPED_TRACE(a.file);
        const Loaded& l = load(a);
        EXPECT_EQ(l.fileVersion, a.version);
        VdbFileInfo info = readVdbFileInfo(sharedAsset("vdb/" + a.file));
        EXPECT_EQ(info.fileVersion, l.fileVersion);
        ASSERT_EQ(info.grids.size(), l.fileGridNames.size());
        for (size_t i = 0; i < info.grids.size(); ++i) {
            EXPECT_EQ(info.grids[i].name, l.fileGridNames[i]);
            EXPECT_TRUE(info.grids[i].scalar);
        }
        ASSERT_EQ(l.result.grids.size(), a.grids.size());
        for (size_t g = 0; g < a.grids.size(); ++g) {
            const NanoGrid& nano = l.result.grids[g];
            const openvdb::FloatGrid& ref = *l.reference.at(a.grids[g]);
            SCOPED_TRACE(a.grids[g]);
            EXPECT_EQ(nano.name(), a.grids[g]);
            EXPECT_GT(nano.activeVoxelCount(), 0u);
            EXPECT_EQ(nano.activeVoxelCount(), ref.activeVoxelCount());
            const openvdb::CoordBBox box = ref.evalActiveVoxelBoundingBox();
            EXPECT_EQ(nano.indexMin(), (int3{box.min().x(), box.min().y(), box.min().z()}));
            EXPECT_EQ(nano.indexMax(), (int3{box.max().x(), box.max().y(), box.max().z()}));
            EXPECT_NEAR(nano.voxelSize().x, ref.voxelSize().x(), 1e-6);
            // World bounds: the index box widened by one voxel (trilinear support) through the file's transform.
            openvdb::BBoxd ib(box.min().asVec3d() - openvdb::Vec3d(1), box.max().asVec3d() + openvdb::Vec3d(1));
            openvdb::BBoxd wb = ref.transform().indexToWorld(ib);
            Bounds3f b = nano.worldBounds();
            for (int k = 0; k < 3; ++k) {
                const double tol = 1e-4 * std::max(1.0, std::abs(wb.max()[k]));
                EXPECT_NEAR(b.pMin[k], wb.min()[k], tol);
                EXPECT_NEAR(b.pMax[k], wb.max()[k], tol);
            }
            EXPECT_LE(nano.sizeBytes(), uint64_t(128) << 20);
        }
    }
}

TEST(VdbAssets, FactsFromTheAssetReadme) {
    // The cloud's active box is (-66,-21,-90)..(59,64,63); the fire has no density grid and a translated transform.
    const Loaded& cloud = load(assets()[0]);
    EXPECT_EQ(cloud.result.grids[0].indexMin(), (int3{-66, -21, -90}));
    EXPECT_EQ(cloud.result.grids[0].indexMax(), (int3{59, 64, 63}));
    EXPECT_NEAR(cloud.result.grids[0].voxelSize().x, 3.3333f, 1e-3f);
    const Loaded& fire = load(assets()[1]);
    EXPECT_EQ(fire.fileGridNames, (std::vector<std::string>{"flames", "temperature"}));
    const NanoGrid& flames = fire.result.grids[0];
    EXPECT_EQ(flames.indexMax().x - flames.indexMin().x + 1, 104);
    EXPECT_NEAR(flames.maxValue(), 0.18f, 0.01f);
    EXPECT_NEAR(fire.result.grids[1].maxValue(), 1.27f, 0.01f);
    EXPECT_NEAR(flames.indexToWorld().m[0][3], -96.5f, 1e-4f);
    EXPECT_TRUE(readVdbFileInfo(sharedAsset("vdb/embergen_fire_a_50.vdb")).grids[0].savedAsHalf);
}

TEST(VdbAssets, NanoVdbLookupsEqualOpenVdbLookups) {
    std::mt19937 rng(1234);
    for (const Asset& a : assets()) {
        const Loaded& l = load(a);
        for (size_t g = 0; g < a.grids.size(); ++g) {
            SCOPED_TRACE(a.file + ":" + a.grids[g]);
            const NanoGrid& nano = l.result.grids[g];
            const openvdb::FloatGrid& ref = *l.reference.at(a.grids[g]);
            auto acc = ref.getConstAccessor();
            const int3 lo = nano.indexMin(), hi = nano.indexMax();
            std::uniform_real_distribution<float> ux(lo.x - 2.f, hi.x + 2.f), uy(lo.y - 2.f, hi.y + 2.f), uz(lo.z - 2.f, hi.z + 2.f);
            int nonZero = 0, mismatches = 0, trilinearMismatches = 0;
            for (int i = 0; i < 20000; ++i) {
                const float3 p{ux(rng), uy(rng), uz(rng)};
                const openvdb::Coord c(int(std::floor(p.x)), int(std::floor(p.y)), int(std::floor(p.z)));
                const float expected = acc.getValue(c);
                nonZero += expected != 0.f;
                mismatches += nano.value({c.x(), c.y(), c.z()}) != expected;
                const float tri = float(openvdb::tools::BoxSampler::sample(acc, openvdb::Vec3R(p.x, p.y, p.z)));
                trilinearMismatches += std::abs(nano.sampleTrilinear(p) - tri) > 1e-5f * std::max(1.f, std::abs(tri));
            }
            EXPECT_EQ(mismatches, 0);
            EXPECT_EQ(trilinearMismatches, 0);
            EXPECT_GT(nonZero, 200);  // the points do reach the data
        }
    }
}

TEST(VdbAssets, MajorantBoundsTrilinearDensityEverywhere) {
    std::mt19937 rng(99);
    for (const Asset& a : assets()) {
        SCOPED_TRACE(a.file);
        const Loaded& l = load(a);
        ASSERT_TRUE(l.result.majorant.has_value());
        const MajorantGrid& m = *l.result.majorant;
        const NanoGrid& nano = l.result.grids[0];
        const MajorantGridHeader& h = m.header();
        EXPECT_EQ(h.brickSize, 8u);
        // The domain covers the trilinear support [min - 1, max + 1].
        for (int k = 0; k < 3; ++k) {
            EXPECT_LE(h.origin[k], nano.indexMin()[k] - 1);
            EXPECT_GE(h.origin[k] + int(h.dims[k] * h.brickSize), nano.indexMax()[k] + 1);
        }
        std::uniform_real_distribution<float> u(0.f, 1.f);
        int violations = 0;
        for (int i = 0; i < 100000; ++i) {
            float3 p;
            for (int k = 0; k < 3; ++k) {
                // Half the points near cell faces, where the widening matters.
                const float span = float(h.dims[k] * h.brickSize);
                p[k] = float(h.origin[k]) + u(rng) * span;
                if (i & 1) p[k] = float(h.origin[k]) + std::round(u(rng) * float(h.dims[k])) * float(h.brickSize) + (u(rng) - 0.5f) * 0.2f;
            }
            const float d = nano.sampleTrilinear(p);
            violations += d > m.lookup(p) * (1.f + 1e-6f) + 1e-7f;
        }
        EXPECT_EQ(violations, 0);
        EXPECT_NEAR(m.maxValue(), nano.maxValue(), 1e-6f);
        // Not a trivial bound: a good share of cells is far below the global maximum.
        size_t low = 0;
        for (float c : m.cells()) low += c < 0.5f * m.maxValue();
        EXPECT_GT(double(low) / double(m.cells().size()), 0.2);
    }
}

TEST(VdbAssets, MajorantCellsEqualTheWidenedVoxelMaximum) {
    std::mt19937 rng(5);
    for (const Asset& a : {assets()[0], assets()[1], assets()[2]}) {
        SCOPED_TRACE(a.file);
        const Loaded& l = load(a);
        const MajorantGrid& m = *l.result.majorant;
        const MajorantGridHeader& h = m.header();
        auto acc = l.reference.at(a.grids[0])->getConstAccessor();
        const int B = int(h.brickSize);
        for (int n = 0; n < 300; ++n) {
            const uint32_t cx = rng() % h.dims[0], cy = rng() % h.dims[1], cz = rng() % h.dims[2];
            float expected = 0.f;
            for (int z = h.origin[2] + int(cz) * B - 1; z <= h.origin[2] + int(cz + 1) * B + 1; ++z)
                for (int y = h.origin[1] + int(cy) * B - 1; y <= h.origin[1] + int(cy + 1) * B + 1; ++y)
                    for (int x = h.origin[0] + int(cx) * B - 1; x <= h.origin[0] + int(cx + 1) * B + 1; ++x)
                        expected = std::max(expected, acc.getValue(openvdb::Coord(x, y, z)));
            ASSERT_EQ(m.cells()[m.cellIndex(cx, cy, cz)], expected) << "cell " << cx << "," << cy << "," << cz;
        }
    }
}
