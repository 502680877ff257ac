// SceneFileTest: the scene JSON format: every shipped scene parses, fields land where they should, and bad input
// fails with the file, the key path and what was expected.
#include <gtest/gtest.h>

#include "TestUtil.h"
#include "scene/SceneFile.h"

using namespace ghost;
using namespace ghost::test;
namespace fs = std::filesystem;

namespace {
SceneDesc parse(const std::string& json) { return parseSceneJson(json, "scenes/test.json"); }
std::string parseError(const std::string& json) { return errorOf([&] { parse(json); }); }
}  // namespace

TEST(SceneFile, EveryShippedSceneParses) {
    int count = 0;
    for (const auto& entry : fs::directory_iterator(fs::path(GHOST_SOURCE_DIR) / "scenes")) {
        if (entry.path().extension() != ".json") continue;
        SCOPED_TRACE(entry.path().string());
        SceneDesc d = loadSceneFile(entry.path());
        EXPECT_FALSE(d.description.empty());
        EXPECT_TRUE(!d.volumes.empty() || !d.meshes.empty());
        ++count;
    }
    EXPECT_GE(count, 11);
}

TEST(SceneFile, ReadsEveryField) {
    SceneDesc d = parse(R"({
      "camera": {"position": [1,2,3], "target": [0,1,0], "up": [0,1,0], "fovY": 30,
                 "keyframes": [{"time": 0, "position": [1,2,3]}, {"time": 2, "position": [4,5,6], "target": [1,1,1]}]},
      "volumes": [{"name": "smoke", "file": "vdb/smoke_##.vdb", "firstFrame": 3, "lastFrame": 12, "fps": 30, "loop": false,
                   "densityGrid": "", "emissionGrid": "flames", "temperatureGrid": "temperature", "densityScale": 2,
                   "albedo": [0.5, 0.6, 0.7], "anisotropy": -0.5, "emissionScale": 3, "temperatureScale": 800,
                   "temperatureOffset": 100,
                   "transform": {"translate": [1,0,0], "rotateDegrees": [0, 90, 0], "scale": [2, 2, 2]}}],
      "meshes": [{"file": "${GENERATED}/street.glb", "transform": {"scale": 3}}],
      "lights": [{"type": "quad", "position": [0,3,0], "u": [1,0,0], "v": [0,0,1], "radiance": [1,2,3], "twoSided": true},
                 {"type": "point", "position": [0,1,0], "intensity": [5,5,5]},
                 {"type": "spot", "position": [0,1,0], "direction": [0,-2,0], "intensity": [1,1,1], "coneAngle": 40, "falloffAngle": 10}],
      "environment": {"file": "../sky.exr", "intensity": 2, "rotateDegrees": 45},
      "render": {"resolution": [320, 200], "maxBounces": 3}
    })");
    EXPECT_EQ(d.camera.fovY, 30.f);
    ASSERT_EQ(d.camera.keyframes.size(), 2u);
    EXPECT_EQ(d.camera.keyframes[0].target, (float3{0, 1, 0}));  // defaults to the camera's target
    EXPECT_EQ(d.camera.keyframes[1].position, (float3{4, 5, 6}));
    ASSERT_EQ(d.volumes.size(), 1u);
    const VolumeDesc& v = d.volumes[0];
    EXPECT_TRUE(v.isSequence);
    EXPECT_EQ(v.frameCount(), 10);
    EXPECT_EQ(v.framePath(7), fs::path("scenes/vdb/smoke_07.vdb"));
    EXPECT_EQ(v.framePath(12), fs::path("scenes/vdb/smoke_12.vdb"));
    EXPECT_FALSE(v.loop);
    EXPECT_EQ(v.fps, 30.f);
    EXPECT_TRUE(v.densityGrid.empty());
    EXPECT_EQ(v.emissionGrid, "flames");
    EXPECT_EQ(v.albedo, (float3{0.5f, 0.6f, 0.7f}));
    EXPECT_EQ(v.anisotropy, -0.5f);
    EXPECT_EQ(v.temperatureScale, 800.f);
    // scale -> rotate Y 90 -> translate: (1,0,0) -> (2,0,0) -> (0,0,-2) -> (1,0,-2)
    float3 p = v.transform.matrix().transformPoint({1, 0, 0});
    EXPECT_NEAR(p.x, 1.f, 1e-5f);
    EXPECT_NEAR(p.y, 0.f, 1e-5f);
    EXPECT_NEAR(p.z, -2.f, 1e-5f);
    ASSERT_EQ(d.meshes.size(), 1u);
    EXPECT_EQ(d.meshes[0].file, (defaultGeneratedDir() / "street.glb").lexically_normal());
    EXPECT_EQ(d.meshes[0].transform.scale, (float3{3, 3, 3}));
    ASSERT_EQ(d.lights.size(), 3u);
    EXPECT_EQ(d.lights[0].type, LightType::Quad);
    EXPECT_TRUE(d.lights[0].twoSided);
    EXPECT_EQ(d.lights[0].emission, (float3{1, 2, 3}));
    EXPECT_EQ(d.lights[2].type, LightType::Spot);
    EXPECT_EQ(d.lights[2].direction, (float3{0, -1, 0}));
    EXPECT_EQ(d.lights[2].falloffAngle, 10.f);
    EXPECT_EQ(d.environment.kind, EnvironmentDesc::Kind::File);
    EXPECT_EQ(d.environment.file, fs::path("sky.exr"));  // relative to scenes/
    EXPECT_EQ(d.environment.rotateDegrees, 45.f);
    EXPECT_EQ(d.render.width, 320u);
    EXPECT_EQ(d.render.height, 200u);
    EXPECT_EQ(d.render.maxBounces, 3u);
}

TEST(SceneFile, Defaults) {
    SceneDesc d = parse(R"({"volumes": [{"file": "a.vdb"}]})");
    EXPECT_EQ(d.volumes[0].densityGrid, "density");
    EXPECT_TRUE(parse(R"({"volumes": [{"file": "a.vdb", "densityGrid": null, "emissionGrid": "e"}]})").volumes[0].densityGrid.empty());
    EXPECT_CONTAINS(parseError(R"({"volumes": [{"file": "a.vdb", "densityGrid": null}]})"),
                    "volumes[0].densityGrid: expected at least one of densityGrid, emissionGrid, temperatureGrid");
    EXPECT_FALSE(d.volumes[0].isSequence);
    EXPECT_EQ(d.volumes[0].name, "volume0");
    EXPECT_EQ(d.environment.kind, EnvironmentDesc::Kind::None);
    EXPECT_EQ(d.render.width, 1280u);
}

TEST(SceneFile, SharedAndGeneratedVariables) {
    SceneFileOptions o;
    o.generatedDir = "/gen";
    o.sharedDir = "/shared";
    SceneDesc d = parseSceneJson(R"({"meshes": [{"file": "${GENERATED}/a.glb"}, {"file": "${SHARED}/assets/b.gltf"}]})",
                                 "x/s.json", o);
    EXPECT_EQ(d.meshes[0].file, fs::path("/gen/a.glb"));
    EXPECT_EQ(d.meshes[1].file, fs::path("/shared/assets/b.gltf"));
    EXPECT_CONTAINS(errorOf([&] { parseSceneJson(R"({"meshes": [{"file": "${HOME}/a.glb"}]})", "s.json", o); }),
                    "meshes[0].file: unknown variable");
}

TEST(SceneFile, ErrorsNameFileKeyAndExpectation) {
    EXPECT_EQ(parseError(R"({"volumes": [{"file": "a.vdb", "albedo": [1, 2]}]})"),
              "scene 'scenes/test.json': volumes[0].albedo: expected an array of 3 numbers");
    EXPECT_EQ(parseError(R"({"volumes": [{"file": "a.vdb", "albedo": [1, 0.5, 2]}]})"),
              "scene 'scenes/test.json': volumes[0].albedo: expected three numbers in [0, 1]");
    EXPECT_CONTAINS(parseError(R"({"volumes": [{"file": "a.vdb", "albdo": [1, 1, 1]}]})"),
                    "scene 'scenes/test.json': volumes[0].albdo: unknown key (expected one of: ");
    EXPECT_CONTAINS(parseError(R"({"volumes": [{"file": "a.vdb", "albdo": [1, 1, 1]}]})"), "albedo");
    EXPECT_CONTAINS(parseError(R"({"camra": {}})"), "scene 'scenes/test.json': camra: unknown key");
    EXPECT_CONTAINS(parseError(R"({"camera": {"fov": 40}})"), "camera.fov: unknown key");
    EXPECT_CONTAINS(parseError(R"({"volumes": [{"name": "x"}]})"), "volumes[0].file: missing (expected a string)");
    EXPECT_CONTAINS(parseError(R"({"lights": [{"type": "area", "position": [0,0,0]}]})"),
                    "lights[0].type: expected \"quad\", \"point\" or \"spot\"");
    EXPECT_CONTAINS(parseError(R"({"lights": [{"type": "point", "position": [0,0,0]}]})"), "lights[0].intensity: missing");
    EXPECT_CONTAINS(parseError(R"({"lights": [{"type": "quad", "position": [0,0,0], "u": [1,0,0], "v": [0,0,1], "intensity": [1,1,1]}]})"),
                    "lights[0].radiance: missing");
    // A zero u is reported as u (it was reported as lights[0].v), a v parallel to u as v.
    EXPECT_CONTAINS(parseError(R"({"lights": [{"type": "quad", "position": [0,0,0], "u": [0,0,0], "v": [0,0,1], "radiance": [1,1,1]}]})"),
                    "lights[0].u: expected a non-zero edge vector");
    EXPECT_CONTAINS(parseError(R"({"lights": [{"type": "quad", "position": [0,0,0], "u": [1,0,0], "v": [2,0,0], "radiance": [1,1,1]}]})"),
                    "lights[0].v: expected an edge vector that is non-zero and not parallel to u");
    EXPECT_CONTAINS(parseError(R"({"render": {"resolution": [0, 10]}})"), "render.resolution: expected [width, height]");
    EXPECT_CONTAINS(parseError(R"({"render": {"maxBounces": 2.5}})"), "render.maxBounces: expected an integer");
    EXPECT_CONTAINS(parseError(R"({"environment": {"file": "a.exr", "color": [1,1,1]}})"), "environment.file: expected exactly one");
    EXPECT_CONTAINS(parseError(R"({"volumes": [{"file": "a.vdb", "firstFrame": 1}]})"),
                    "volumes[0].firstFrame: only valid with a file pattern");
    EXPECT_CONTAINS(parseError(R"({"volumes": [{"file": "a_##.vdb", "firstFrame": 5, "lastFrame": 1}]})"),
                    "volumes[0].lastFrame: expected lastFrame >= firstFrame");
    EXPECT_CONTAINS(parseError(R"({"volumes": [{"file": "a.vdb", "anisotropy": 1}]})"), "volumes[0].anisotropy: expected");
    EXPECT_CONTAINS(parseError(R"({"meshes": [{"file": "a.obj"}]})"), "meshes[0].file: expected a .gltf or .glb file");
    EXPECT_CONTAINS(parseError(R"({"camera": {"keyframes": [{"time": 1}, {"time": 0}]}})"),
                    "camera.keyframes[1].time: expected keyframe times in increasing order");
    EXPECT_CONTAINS(parseError(R"({"volumes": {"file": "a.vdb"}})"), "volumes: expected an array");
    EXPECT_CONTAINS(parseError("{\"volumes\": [}"), "scene 'scenes/test.json': not valid JSON");
    // A number too large for a double (nlohmann throws out_of_range, not parse_error): named with its key path.
    EXPECT_CONTAINS(parseError(R"({"camera": {"fovY": 1e400}})"),
                    "scene 'scenes/test.json': camera.fovY: the number '1e400' is out of range");
    EXPECT_CONTAINS(parseError(R"({"volumes": [{"file": "a.vdb"}, {"file": "b.vdb", "albedo": [0.5, -1e999, 0.5]}]})"),
                    "volumes[1].albedo[1]: the number '-1e999' is out of range");
    // A double that is infinite as a float (what the GPU gets).
    EXPECT_CONTAINS(parseError(R"({"volumes": [{"file": "a.vdb", "densityScale": 1e39}]})"),
                    "volumes[0].densityScale: expected a number within float's range");
    EXPECT_CONTAINS(parseError(R"({"camera": {"position": [0, 1e39, 0]}})"),
                    "camera.position: expected an array of 3 numbers within float's range");
    EXPECT_EQ(errorOf([] { loadSceneFile("no/such/scene.json"); }), "scene 'no/such/scene.json': file not found");
}
