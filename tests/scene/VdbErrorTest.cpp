// VdbErrorTest: bad VDB input fails with messages a user can act on; double and half storage load.
#include <gtest/gtest.h>
#include <openvdb/openvdb.h>

#include <fstream>

#include "TestUtil.h"
#include "core/File.h"
#include "scene/VdbFile.h"

using namespace ghost;
using namespace ghost::test;
namespace fs = std::filesystem;

TEST(VdbErrors, MissingFile) {
    EXPECT_EQ(errorOf([] { loadVdbGrids("/nonexistent/cloud.vdb", {"density"}); }),
              "VDB '/nonexistent/cloud.vdb': file not found");
    VdbLoadOptions o;
    o.context = "scene 's.json': volumes[0] 'cloud'";
    EXPECT_EQ(errorOf([&] { loadVdbGrids("/nonexistent/cloud.vdb", {"density"}, o); }),
              "scene 's.json': volumes[0] 'cloud': VDB '/nonexistent/cloud.vdb': file not found");
}

TEST(VdbErrors, NotAVdbFile) {
    fs::path p = tempDir("vdb") / "text.vdb";
    writeTextFile(p, "this is not a VDB file, just text that is long enough to fill a header\n");
    std::string e = errorOf([&] { loadVdbGrids(p, {"density"}); });
    EXPECT_CONTAINS(e, "VDB '" + p.string() + "': not a readable OpenVDB file");
    EXPECT_CONTAINS(errorOf([&] { readVdbFileInfo(p); }), "not a readable OpenVDB file");
    // The VDB magic number followed by junk: OpenVDB opens it with a nonsense version and no grids.
    fs::path junk = tempDir("vdb") / "junk.vdb";
    std::vector<uint8_t> bytes = {0x20, 0x42, 0x44, 0x56, 0, 0, 0, 0};
    for (int i = 0; i < 200; ++i) bytes.push_back(uint8_t((i * 73 + 11) & 0xff));
    writeBinaryFileAtomic(junk, bytes.data(), bytes.size());
    e = errorOf([&] { loadVdbGrids(junk, {"density"}); });
    EXPECT_CONTAINS(e, "VDB '" + junk.string() + "': not a readable OpenVDB file (its header gives file format version");
    EXPECT_EQ(e.find("not found"), std::string::npos) << e;
}

TEST(VdbErrors, TruncatedFile) {
    std::vector<uint8_t> bytes = readBinaryFile(sharedAsset("vdb/vpt_dragon_fog.vdb"));
    for (double fraction : {0.5, 0.02}) {
        fs::path p = tempDir("vdb") / ("truncated_" + std::to_string(int(fraction * 100)) + ".vdb");
        writeBinaryFileAtomic(p, bytes.data(), size_t(double(bytes.size()) * fraction));
        std::string e = errorOf([&] { loadVdbGrids(p, {"density"}); });
        SCOPED_TRACE(e);
        EXPECT_CONTAINS(e, p.string());
        EXPECT_TRUE(e.find("truncated") != std::string::npos || e.find("not a readable OpenVDB file") != std::string::npos);
    }
}

namespace {
// A 110x110x100 fog volume, ~2.7 MB: half-float storage with the old (pre-blosc, uncompressed active mask)
// compression, or float storage with this OpenVDB's default compression.
fs::path writeLargeFog(const std::string& name, bool oldHalfFormat) {
    openvdb::initialize();
    auto grid = openvdb::FloatGrid::create(0.f);
    grid->setName("density");
    grid->setGridClass(openvdb::GRID_FOG_VOLUME);
    auto acc = grid->getAccessor();
    for (int x = 0; x < 110; ++x)
        for (int y = 0; y < 110; ++y)
            for (int z = 0; z < 100; ++z) acc.setValue({x, y, z}, 0.5f + 0.001f * float((x * 7 + y * 3 + z) % 100));
    grid->setSaveFloatAsHalf(oldHalfFormat);
    const fs::path p = tempDir("vdb") / name;
    openvdb::io::File file(p.string());
    if (oldHalfFormat) file.setCompression(openvdb::io::COMPRESS_ACTIVE_MASK);
    file.write({grid});
    return p;
}
}  // namespace

TEST(VdbErrors, FileEndingBeforeItsGridDataIsRefusedNamingTheGrid) {
    // OpenVDB reads uncompressed voxel data without checking the stream: these loaded whole-looking with exit 0.
    for (bool oldHalf : {true, false}) {
        const fs::path whole = writeLargeFog(oldHalf ? "fog_half_old.vdb" : "fog_float_new.vdb", oldHalf);
        const std::vector<uint8_t> bytes = readBinaryFile(whole);
        ASSERT_GT(bytes.size(), 2500000u);
        EXPECT_EQ(loadVdbGrids(whole, {"density"}).grids.size(), 1u);
        for (size_t length : {50000u, 500000u, 1500000u, 2400000u}) {
            const fs::path p = tempDir("vdb") / ("cut_" + std::to_string(length) + "_" + whole.filename().string());
            writeBinaryFileAtomic(p, bytes.data(), length);
            const std::string e = errorOf([&] { loadVdbGrids(p, {"density"}); });
            SCOPED_TRACE(e);
            EXPECT_CONTAINS(e, "grid 'density' in '" + p.string() + "': the file ends at byte " +
                                   std::to_string(length) + ", before the end of the grid's data at byte ");
            EXPECT_CONTAINS(e, "truncated");
            EXPECT_CONTAINS(errorOf([&] { readVdbFileInfo(p); }), "truncated");
        }
    }
    // A real half-float file (EmberGen) cut inside its second grid names that grid.
    const std::vector<uint8_t> fire = readBinaryFile(sharedAsset("vdb/embergen_fire_a_50.vdb"));
    const fs::path cut = tempDir("vdb") / "fire_cut.vdb";
    writeBinaryFileAtomic(cut, fire.data(), fire.size() - 1000);
    EXPECT_CONTAINS(errorOf([&] { loadVdbGrids(cut, {"temperature"}); }), "grid 'flames' in '" + cut.string() + "'");
}

TEST(VdbErrors, MissingGridListsTheGridsThatAre) {
    fs::path cloud = sharedAsset("vdb/wdas_cloud_sixteenth.vdb");
    EXPECT_EQ(errorOf([&] { loadVdbGrids(cloud, {"smoke"}); }),
              "grid 'smoke' not found in '" + cloud.string() + "' (grids: density)");
    fs::path fire = sharedAsset("vdb/embergen_fire_a_50.vdb");
    EXPECT_CONTAINS(errorOf([&] { loadVdbGrids(fire, {"density"}); }), "(grids: flames, temperature)");
}

namespace {
fs::path writeMixedFile() {
    openvdb::initialize();
    fs::path p = tempDir("vdb") / "mixed.vdb";
    auto vel = openvdb::Vec3SGrid::create();
    vel->setName("velocity");
    vel->tree().setValue(openvdb::Coord(1, 2, 3), openvdb::Vec3s(1, 0, 0));
    auto dbl = openvdb::DoubleGrid::create(0.0);
    dbl->setName("density");
    dbl->tree().setValue(openvdb::Coord(4, 5, 6), 0.25);
    dbl->tree().setValue(openvdb::Coord(4, 5, 7), 0.75);
    dbl->setTransform(openvdb::math::Transform::createLinearTransform(0.5));
    auto half = openvdb::FloatGrid::create(0.f);
    half->setName("halfDensity");
    half->tree().setValue(openvdb::Coord(0, 0, 0), 0.5f);
    half->setSaveFloatAsHalf(true);
    openvdb::io::File(p.string()).write({vel, dbl, half});
    return p;
}
}  // namespace

TEST(VdbErrors, VectorGridWhereAScalarIsExpected) {
    fs::path p = writeMixedFile();
    EXPECT_EQ(errorOf([&] { loadVdbGrids(p, {"velocity"}); }),
              "grid 'velocity' in '" + p.string() + "' holds vec3s values; expected a scalar grid (float or half)");
    VdbFileInfo info = readVdbFileInfo(p);
    ASSERT_EQ(info.grids.size(), 3u);
    for (const VdbGridInfo& g : info.grids) {
        EXPECT_EQ(g.scalar, g.name != "velocity");
        if (g.name == "velocity") {
            EXPECT_EQ(g.valueType, "vec3s");
        }
        if (g.name == "density") {
            EXPECT_EQ(g.valueType, "double");
        }
        if (g.name == "halfDensity") {
            EXPECT_TRUE(g.savedAsHalf);
        }
    }
}

TEST(VdbErrors, DoubleAndHalfGridsLoadAsFloat) {
    fs::path p = writeMixedFile();
    VdbLoadOptions o;
    o.majorantGrid = "density";
    VdbLoadResult r = loadVdbGrids(p, {"density", "halfDensity"}, o);
    ASSERT_EQ(r.grids.size(), 2u);
    EXPECT_EQ(r.grids[0].value({4, 5, 6}), 0.25f);
    EXPECT_EQ(r.grids[0].value({4, 5, 7}), 0.75f);
    EXPECT_EQ(r.grids[0].activeVoxelCount(), 2u);
    EXPECT_NEAR(r.grids[0].indexToWorld().m[0][0], 0.5f, 1e-6f);
    EXPECT_EQ(r.grids[1].value({0, 0, 0}), 0.5f);  // 0.5 is exact in half
    ASSERT_TRUE(r.majorant.has_value());
    EXPECT_EQ(r.majorant->maxValue(), 0.75f);
    EXPECT_EQ(r.majorant->lookup({4.f, 5.f, 6.5f}), 0.75f);
}

TEST(VdbErrors, GridOverTheStorageBufferLimitIsRefused) {
    VdbLoadOptions o;
    o.maxGridBytes = uint64_t(1) << 20;
    std::string e = errorOf([&] { loadVdbGrids(sharedAsset("vdb/wdas_cloud_sixteenth.vdb"), {"density"}, o); });
    EXPECT_CONTAINS(e, "grid 'density' in '");
    EXPECT_CONTAINS(e, "over the device's storage-buffer limit of 1 MiB (maxStorageBufferRange)");
}

TEST(VdbErrors, FilesThatCrashedOpenVdbUnderTheFuzzerAreErrors) {
    // Inputs fuzz_vdb (fuzz/FuzzVdb.cpp) found from our generated seeds: under ASan, OpenVDB 10 made allocations
    // sized by values it never read (blosc) or leaked nodes when a read threw. Outside the sanitizers each must end
    // as a ghost::Error naming the file (or load), never as another exception.
    const fs::path dir = fs::path(GHOST_SOURCE_DIR) / "tests/scene/data/fuzz_vdb";
    size_t files = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
        ++files;
        const fs::path path = entry.path();
        VdbLoadOptions options;
        options.maxGridBytes = uint64_t(64) << 20;
        try {
            (void)loadVdbGrids(path, {"density"}, options);
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
        } catch (const std::exception& e) {
            ADD_FAILURE() << path << ": not a ghost::Error: " << e.what();
        }
    }
    EXPECT_EQ(files, 4u);
}
