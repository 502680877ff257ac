// SceneTest: every shipped scene loads (volumes, meshes, BVH, lights, environment, camera) with what its file
// says; errors from parts name the scene file and the entry.
#include <gtest/gtest.h>

#include <random>

#include "TestUtil.h"
#include "core/File.h"
#include "scene/Scene.h"
#include "scene/VdbFile.h"

using namespace ghost;
using namespace ghost::test;
namespace fs = std::filesystem;

namespace {
std::unique_ptr<Scene> loadScene(const std::string& name) {
    SceneLoadOptions o;
    o.volume.prefetchFrames = 1;
    return Scene::load(sceneFile(name), o);
}
}  // namespace

TEST(Scene, DefaultScene) {
    auto s = loadScene("default.json");
    ASSERT_EQ(s->volumes().size(), 1u);
    EXPECT_TRUE(s->volumes()[0].frame().density.has_value());
    EXPECT_EQ(s->mesh().triangleCount(), 2u + 12u);
    EXPECT_EQ(s->lights().size(), 2u);  // the quad and the environment colour
    EXPECT_EQ(s->lights().environmentIndex(), 1u);
    ASSERT_TRUE(s->environment());
    EXPECT_TRUE(s->environment()->isConstant());
    EXPECT_EQ(s->camera().gpuData().resolution.x, 640.f);
    // Voxel (i, j, k) is centred at (-0.5, 0, -0.5) + (i + 0.5, j + 0.5, k + 0.5) / 32; bounds add one voxel.
    const NanoGrid& g = *s->volumes()[0].frame().density;
    Bounds3f vb = s->volumes()[0].frame().worldBounds;
    EXPECT_NEAR(vb.pMin.y, (g.indexMin().y - 1 + 0.5f) / 32.f, 1e-4f);
    EXPECT_NEAR(vb.pMax.x, -0.5f + (g.indexMax().x + 1 + 0.5f) / 32.f, 1e-4f);
    EXPECT_GT(g.indexMin().y, 0);  // the blob floats above the ground
}

TEST(Scene, SharedAssetScenes) {
    auto cloud = loadScene("cloud.json");
    Bounds3f b = cloud->volumes()[0].frame().worldBounds;
    EXPECT_NEAR(b.pMin.x, (-66 - 1) * 3.33333f * 0.01f, 1e-3f);  // the scene's scale 0.01 applies
    EXPECT_NEAR(b.pMax.y, (64 + 1) * 3.33333f * 0.01f, 1e-3f);
    EXPECT_FALSE(cloud->environment()->isConstant());
    EXPECT_GT(cloud->volumes()[0].gpuParams().majorantMax, 0.f);

    auto fire = loadScene("explosion.json");
    const Volume& v = fire->volumes()[0];
    EXPECT_TRUE(v.animated());
    EXPECT_EQ(v.desc().frameCount(), 8);
    // z-up files turned y-up and lifted to stand on y = 0.
    EXPECT_NEAR(v.frame().worldBounds.pMin.y, 0.f, 0.03f);
    EXPECT_GT(v.frame().worldBounds.pMax.y, 1.f);
    EXPECT_TRUE(fire->camera().animated());

    auto cornell = loadScene("cornell_smoke.json");
    EXPECT_EQ(cornell->mesh().triangleCount(), 32u);
    EXPECT_EQ(cornell->lights().size(), 2u);  // the two emissive ceiling triangles
    Bounds3f fog = cornell->volumes()[0].frame().worldBounds, box = cornell->mesh().bounds();
    for (int k = 0; k < 3; ++k) {
        EXPECT_GE(fog.pMin[k], box.pMin[k] - 0.05f);
        EXPECT_LE(fog.pMax[k], box.pMax[k] + 0.05f);
    }
    // The camera looks into the open side of the box.
    for (float2 px : {float2{256, 256}, float2{100, 100}, float2{400, 450}}) {
        Ray r = cornell->camera().primaryRay(px.x, px.y);
        TriangleHit hit = cornell->bvh().closestHit(r);
        ASSERT_TRUE(hit.hit());
        EXPECT_LT(r.o.z + r.d.z * hit.t, -9.05f);  // inside the box, past its open side
    }

    auto plume = loadScene("plume.json");
    EXPECT_EQ(plume->volumes()[0].desc().anisotropy, -0.95f);
}

TEST(Scene, GeneratedScenes) {
    auto street = loadScene("street.json");
    EXPECT_EQ(street->lights().size(), 4u + 2u * 57u + 1u);  // quads, sign triangles, environment
    auto smoke = loadScene("street_smoke.json");
    EXPECT_NEAR(smoke->volumes()[0].frame().worldBounds.centroid().z, -12.f, 0.2f);
    auto fog = loadScene("fog_animated.json");
    EXPECT_TRUE(fog->volumes()[0].animated());
    EXPECT_EQ(fog->lights().lights()[0].type, uint32_t(PackedLightType::Spot));
    auto plume = loadScene("smoke_plume.json");
    EXPECT_EQ(plume->lights().lights()[0].type, uint32_t(PackedLightType::Point));
}

TEST(Scene, CloudAtTwoResolutionsIsTheSameCloud) {
    auto lo = loadScene("cloud_128.json");
    auto hi = loadScene("cloud_512.json");
    const VolumeFrame& a = lo->volumes()[0].frame();
    const VolumeFrame& b = hi->volumes()[0].frame();
    EXPECT_LT(b.density->sizeBytes(), uint64_t(128) << 20) << "must fit lavapipe's storage-buffer limit";
    EXPECT_GT(b.density->activeVoxelCount(), 40 * a.density->activeVoxelCount());
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(a.worldBounds.pMin[k], b.worldBounds.pMin[k], 4 * 2.f / 128);  // within 4 coarse voxels
        EXPECT_NEAR(a.worldBounds.pMax[k], b.worldBounds.pMax[k], 4 * 2.f / 128);
    }
    // Same function, sampled finer: mean density over random world points agrees.
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> u(-0.9f, 0.9f);
    double sa = 0, sb = 0;
    for (int i = 0; i < 20000; ++i) {
        float3 p{u(rng), u(rng), u(rng)};
        sa += a.density->sampleTrilinear(a.density->worldToIndex().transformPoint(p));
        sb += b.density->sampleTrilinear(b.density->worldToIndex().transformPoint(p));
    }
    EXPECT_GT(sa, 100.0);
    EXPECT_NEAR(sa / sb, 1.0, 0.1);
    // And the majorant bounds the generated cloud too.
    int violations = 0;
    for (int i = 0; i < 50000; ++i) {
        float3 p = a.density->worldToIndex().transformPoint({u(rng), u(rng), u(rng)});
        violations += a.density->sampleTrilinear(p) > a.majorant->lookup(p) * (1 + 1e-6f);
    }
    EXPECT_EQ(violations, 0);
}

TEST(Scene, ErrorsNameTheSceneAndEntry) {
    fs::path dir = tempDir("scenes");
    const std::string cloud = (fs::path(GHOST_SHARED_DIR) / "assets/vdb/wdas_cloud_sixteenth.vdb").lexically_normal().string();
    writeTextFile(dir / "bad_grid.json", R"({"volumes": [{"name": "cloud", "file": ")" + cloud + R"(", "densityGrid": "smoke"}]})");
    EXPECT_EQ(errorOf([&] { Scene::load(dir / "bad_grid.json"); }),
              "scene '" + (dir / "bad_grid.json").string() + "': volumes[0] 'cloud': grid 'smoke' not found in '" + cloud +
                  "' (grids: density)");
    writeTextFile(dir / "bad_mesh.json", R"({"meshes": [{"file": "missing.glb"}]})");
    EXPECT_EQ(errorOf([&] { Scene::load(dir / "bad_mesh.json"); }),
              "scene '" + (dir / "bad_mesh.json").string() + "': meshes[0]: glTF '" + (dir / "missing.glb").string() +
                  "': file not found");
    writeTextFile(dir / "bad_key.json", R"({"volumes": [], "lightz": []})");
    EXPECT_CONTAINS(errorOf([&] { Scene::load(dir / "bad_key.json"); }), "bad_key.json': lightz: unknown key");
    SceneLoadOptions small;
    small.volume.maxGridBytes = uint64_t(1) << 20;
    writeTextFile(dir / "big.json", R"({"volumes": [{"name": "cloud", "file": ")" + cloud + R"("}]})");
    EXPECT_CONTAINS(errorOf([&] { Scene::load(dir / "big.json", small); }), "limit of 1 MiB (maxStorageBufferRange)");
}

TEST(Scene, ACameraBeyondFloatPrecisionOfTheSceneIsRefused) {
    // A camera at 1e38 rendered noise 50x slower with no word. Float resolves a position D along a ray to about
    // D * 2^-24: more than 1.7e6 scene sizes away that error exceeds a tenth of the scene, and the file is refused.
    fs::path dir = tempDir("scenes_far");
    auto sceneWith = [&](const std::string& name, const std::string& camera, bool light) {
        writeTextFile(dir / name, R"({"camera": )" + camera + R"(, "lights": [)" +
                                      std::string(light ? R"({"type": "quad", "position": [0, 0, 0], "u": [1, 0, 0],
                                      "v": [0, 0, 1], "radiance": [1, 1, 1]})" : "") +
                                      R"(], "environment": {"color": [0.1, 0.1, 0.1]}})");
        return dir / name;
    };
    const fs::path far = sceneWith("far.json", R"({"position": [0, 0, 1e38], "target": [0, 0, 0]})", true);
    const std::string e = errorOf([&] { Scene::load(far); });
    EXPECT_CONTAINS(e, "scene '" + far.string() + "': camera.position: [0, 0, 1e+38] is 1e+38 from the scene's bounds");
    EXPECT_CONTAINS(e, "expected the camera within 1677721 scene sizes of the scene");
    const fs::path key = sceneWith("far_key.json", R"({"position": [0, 0, 5], "target": [0, 0, 0], "keyframes": [
        {"time": 0, "position": [0, 0, 5], "target": [0, 0, 0]}, {"time": 1, "position": [0, 4e6, 0], "target": [0, 0, 0]}]})",
                                   true);
    EXPECT_CONTAINS(errorOf([&] { Scene::load(key); }), "camera.keyframes[1].position: [0, 4e+06, 0]");
    // Far but within the bound (a warning), near, and an environment-only scene (only directions matter) load.
    EXPECT_NO_THROW(Scene::load(sceneWith("warn.json", R"({"position": [0, 0, 1e5], "target": [0, 0, 0]})", true)));
    EXPECT_NO_THROW(Scene::load(sceneWith("near.json", R"({"position": [0, 0, 5], "target": [0, 0, 0]})", true)));
    EXPECT_NO_THROW(Scene::load(sceneWith("sky.json", R"({"position": [0, 0, 1e38], "target": [0, 0, 0]})", false)));
}

TEST(Scene, UpdateAdvancesCameraAndVolumes) {
    SceneLoadOptions o;
    o.volume.waitForFrames = true;
    auto s = Scene::load(sceneFile("fog_animated.json"), o);
    SceneChanges c0 = s->update(0.0, 0);
    EXPECT_TRUE(c0.volumes.empty());
    const float3 p0 = s->camera().state().position;
    SceneChanges c1 = s->update(2.5 / 24, 1);
    ASSERT_EQ(c1.volumes.size(), 1u);
    EXPECT_EQ(s->volumes()[0].frame().frame, 2);
    EXPECT_TRUE(c1.camera);
    EXPECT_FALSE(s->camera().state().position == p0);
}
