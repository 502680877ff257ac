// ghost-compare's parts on the CPU: the reference cache key, the scene's asset list, the equal-time arithmetic,
// the choice of crops, the option checks.
#include <gtest/gtest.h>

#include "CompareOptions.h"
#include "Comparison.h"
#include "EqualTime.h"
#include "Reference.h"
#include "ReportImages.h"
#include "SceneAssets.h"
#include "core/Error.h"

using namespace ghost;
using namespace ghost::compare;

TEST(CompareReferenceKey, ChangesWithEverySetting) {
    ReferenceSettings s;
    s.graphFile = std::string(GHOST_SOURCE_DIR) + "/graphs/reference.json";
    s.spp = 64;
    s.res = {16, 16};
    const std::string k = ReferenceCache::key("scenehash", s, 0.0);
    EXPECT_EQ(k, ReferenceCache::key("scenehash", s, 0.0));
    EXPECT_NE(k, ReferenceCache::key("otherscene", s, 0.0));
    EXPECT_NE(k, ReferenceCache::key("scenehash", s, 0.5));
    ReferenceSettings t = s;
    t.spp = 65;
    EXPECT_NE(k, ReferenceCache::key("scenehash", t, 0.0));
    t = s;
    t.res = {16, 17};
    EXPECT_NE(k, ReferenceCache::key("scenehash", t, 0.0));
    t = s;
    t.seed = 1;
    EXPECT_NE(k, ReferenceCache::key("scenehash", t, 0.0));
    // A --reference-set, and its value.
    t = s;
    t.overrides.push_back(parsePropertyOverride("PathTracer.maxBounces=1", "--reference-set"));
    const std::string k1 = ReferenceCache::key("scenehash", t, 0.0);
    EXPECT_NE(k, k1);
    t.overrides.back() = parsePropertyOverride("PathTracer.maxBounces=2", "--reference-set");
    EXPECT_NE(k1, ReferenceCache::key("scenehash", t, 0.0));
}

// The key holds a hash of the code that renders the reference: every file under shaders/ and under passes/<Type>/
// of the reference graph's pass types; the hash is stable within a process and differs from the graph-only one.
TEST(CompareReferenceKey, CoversTheKernelSources) {
    const std::string graph = std::string(GHOST_SOURCE_DIR) + "/graphs/reference.json";
    const std::string& h = ReferenceCache::codeHash(graph);
    EXPECT_EQ(h.size(), 16u) << h;
    EXPECT_EQ(h, ReferenceCache::codeHash(graph));
    // Another graph with other pass types hashes other directories.
    EXPECT_NE(h, ReferenceCache::codeHash(std::string(GHOST_SOURCE_DIR) + "/graphs/ghost_restir.json"));
}

TEST(CompareSceneAssets, ListsEveryFileTheSceneReads) {
    const SceneDesc d = loadSceneFile(std::string(GHOST_SOURCE_DIR) + "/scenes/fog_animated.json");
    const auto files = sceneAssets(d);
    ASSERT_FALSE(files.empty());
    EXPECT_EQ(files.front(), d.sourceFile);
    size_t vdbs = 0;
    for (const auto& f : files) vdbs += f.extension() == ".vdb";
    EXPECT_EQ(vdbs, size_t(d.volumes[0].frameCount())) << "every frame of the sequence";
    EXPECT_TRUE(sceneIsAnimated(d));
    const SceneDesc def = loadSceneFile(std::string(GHOST_SOURCE_DIR) + "/scenes/default.json");
    EXPECT_FALSE(sceneIsAnimated(def));
    bool bin = false;
    for (const auto& f : sceneAssets(def)) bin |= f.filename() == "default_ground.bin";
    EXPECT_TRUE(bin) << "the glTF's buffer";
}

TEST(CompareEqualTime, PathsPerPixelFromTheLinearModel) {
    EXPECT_EQ(sppForTime(42.0, 2.0, 10.0), 4u);
    EXPECT_EQ(sppForTime(1.0, 2.0, 10.0), 1u) << "never below one path";
    EXPECT_EQ(sppForTime(1e9, 0.0, 1.0), 4096u) << "clamped";
    EXPECT_EQ(sppForTime(10.0, 0.0, 0.0), 1u) << "no measured cost";
    std::vector<FrameTiming> t(3);
    for (size_t i = 0; i < t.size(); ++i) t[i].passMs = {{"PathTracer", i == 0 ? 100.0 : 8.0}, {"ToneMapper", 1.0}};
    const Calibration c = calibrationOf(t, {"PathTracer"}, 2);
    EXPECT_DOUBLE_EQ(c.samplerMs, 8.0) << "the first frame (kernel compile) is left out";
    EXPECT_DOUBLE_EQ(c.overheadMs, 1.0);
    EXPECT_EQ(c.spp, 2u);
}

TEST(CompareCrops, FallWhereTheMethodsDiffer) {
    Image a(32, 32, 0.1f), b(32, 32, 0.1f);
    for (uint32_t y = 20; y < 28; ++y)
        for (uint32_t x = 4; x < 12; ++x) b.pixel(x, y)[3] = 0.9f;  // b is worse in one 8x8 block
    const auto crops = chooseCrops({&a, &b});
    ASSERT_EQ(crops.size(), 2u);
    EXPECT_EQ(crops[0].size, 8u);
    EXPECT_EQ(crops[0].x, 4u);
    EXPECT_EQ(crops[0].y, 20u);
    const bool overlap = crops[1].x < crops[0].x + 8 && crops[0].x < crops[1].x + 8 && crops[1].y < crops[0].y + 8 &&
                         crops[0].y < crops[1].y + 8;
    EXPECT_FALSE(overlap);
    const Image c = crop(b, crops[0]);
    EXPECT_FLOAT_EQ(c.pixel(0, 0)[3], 0.9f);
}

TEST(CompareOptions, UnknownGraphListsTheAvailableOnes) {
    const auto dir = std::filesystem::path(GHOST_SOURCE_DIR) / "graphs";
    try {
        resolveGraphs("null_scattering,baseline_missing", dir);
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("unknown graph 'baseline_missing'"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("null_scattering"), std::string::npos) << e.what();
    }
    EXPECT_THROW(resolveGraphs("null_scattering,null_scattering", dir), Error);
    auto m = resolveGraphs("null_scattering,reference", dir);
    ASSERT_EQ(m.size(), 2u);
    EXPECT_EQ(m[1].name, "reference");
}

TEST(CompareUnit, EqualTimeExpandsNullScatteringPerOtherMethod) {
    using compare::Comparison;
    using compare::MethodSpec;
    const std::vector<MethodSpec> three = {{"ghost_restir", "g.json", ""}, {"null_scattering", "n.json", ""},
                                           {"baseline", "b.json", ""}};
    auto e = Comparison::expandEqualTime(three, true);
    ASSERT_EQ(e.size(), 4u);
    EXPECT_EQ(e[1].name, "null_scattering@ghost_restir");
    EXPECT_EQ(e[1].matchTo, "ghost_restir");
    EXPECT_EQ(e[2].name, "null_scattering@baseline");
    EXPECT_EQ(e[2].file, "n.json");
    EXPECT_TRUE(Comparison::isNullScattering(e[2]));
    EXPECT_EQ(e[3].name, "baseline");
    // Equal frames, or one other method: unchanged.
    EXPECT_EQ(Comparison::expandEqualTime(three, false).size(), 3u);
    EXPECT_EQ(Comparison::expandEqualTime({three[0], three[1]}, true)[1].name, "null_scattering");
}
