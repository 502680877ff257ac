// MeshTest: glTF loading (.gltf and .glb, node transforms, materials with emissive strength) and its errors.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "TestUtil.h"
#include "core/File.h"
#include "scene/Mesh.h"

using namespace ghost;
using namespace ghost::test;
namespace fs = std::filesystem;

namespace {
fs::path cornell() { return sharedAsset("gltf/cornell_box_007renderer/cornell_box.gltf"); }
}  // namespace

TEST(Mesh, CornellBoxLoads) {
    TriangleMesh m = loadGltf(cornell());
    EXPECT_EQ(m.triangleCount(), 32u);
    EXPECT_EQ(m.materials.size(), 11u);  // 10 in the file + the default
    // The light: emissiveFactor (1, 0.706, 0.235) x KHR_materials_emissive_strength 17.
    const Material& light = m.materials[9];
    EXPECT_NEAR(light.emission.x, 17.f, 1e-4f);
    EXPECT_NEAR(light.emission.y, 0.70588f * 17.f, 1e-3f);
    EXPECT_NEAR(light.emission.z, 0.23529f * 17.f, 1e-3f);
    EXPECT_NEAR(m.materials[0].baseColor.x, 0.725f, 1e-5f);
    EXPECT_NEAR(m.materials[0].roughness, 0.9f, 1e-5f);
    EXPECT_FALSE(m.materials[0].emissive());
    // Nodes rotate the z-down file by +90 degrees about X: the floor is at y = -1, the light just under the ceiling.
    Bounds3f b = m.bounds();
    EXPECT_NEAR(b.pMin.y, -1.0f, 0.02f);
    EXPECT_NEAR(b.pMax.y, 0.99f, 0.02f);
    EXPECT_NEAR(b.pMin.z, -11.04f, 0.01f);
    EXPECT_NEAR(b.pMax.z, -9.01f, 0.01f);
    int lightTris = 0;
    for (size_t t = 0; t < m.triangleCount(); ++t) {
        if (m.materialIds[t] != 9) continue;
        ++lightTris;
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(m.position(t, c).y, 0.98f, 0.01f);
        EXPECT_NEAR(m.vertices[m.indices[3 * t]].normal.y, -1.f, 1e-3f) << "the light faces down into the box";
    }
    EXPECT_EQ(lightTris, 2);
    EXPECT_TRUE(m.materialDoubleSided[0]);
}

TEST(Mesh, SceneTransformAppliesAfterNodeTransforms) {
    float4x4 M = float4x4::translate({0, 0, 10}) * float4x4::scale({2, 2, 2});
    TriangleMesh m = loadGltf(cornell(), M);
    Bounds3f b = m.bounds();
    EXPECT_NEAR(b.pMin.y, -2.0f, 0.04f);
    EXPECT_NEAR(b.pMin.z, -12.08f, 0.02f);
}

TEST(Mesh, GeneratedGlbStreetLoads) {
    TriangleMesh m = loadGltf(generatedAsset("street.glb"));
    size_t emissive = 0;
    for (size_t t = 0; t < m.triangleCount(); ++t) emissive += m.materials[m.materialIds[t]].emissive();
    EXPECT_EQ(emissive, 2u * 57u);  // 57 sign quads
    Bounds3f b = m.bounds();
    EXPECT_NEAR(b.pMax.z, 2.f - 2.f, 1e-4f);  // ground quad reaches z = 2, root node translates by -2
    EXPECT_NEAR(b.pMin.y, 0.f, 1e-4f);
}

namespace {
// A copy of the Cornell box glTF with `edit` applied, written to a temp folder (with or without its .bin).
fs::path editedCornell(const std::string& name, const std::function<void(nlohmann::json&)>& edit, bool copyBin) {
    fs::path dir = tempDir("gltf_" + name);
    nlohmann::json j = nlohmann::json::parse(readTextFile(cornell()));
    edit(j);
    fs::path out = dir / "cornell_box.gltf";
    writeTextFile(out, j.dump());
    if (copyBin) fs::copy_file(cornell().parent_path() / "cornell_box.bin", dir / "cornell_box.bin", fs::copy_options::overwrite_existing);
    else fs::remove(dir / "cornell_box.bin");
    return out;
}
}  // namespace

TEST(Mesh, MissingBufferNamesTheFile) {
    fs::path p = editedCornell("nobin", [](nlohmann::json&) {}, false);
    std::string e = errorOf([&] { loadGltf(p); });
    EXPECT_CONTAINS(e, "glTF '" + p.string() + "': buffers[0] refers to 'cornell_box.bin', which is missing");
}

TEST(Mesh, UnsupportedRequiredExtensionIsNamed) {
    for (const char* ext : {"EXT_mesh_gpu_instancing", "KHR_draco_mesh_compression"}) {
        fs::path p = editedCornell(ext, [&](nlohmann::json& j) {
            j["extensionsUsed"].push_back(ext);
            j["extensionsRequired"] = {ext};
        }, true);
        std::string e = errorOf([&] { loadGltf(p); });
        EXPECT_CONTAINS(e, std::string("requires extension '") + ext + "', which this loader does not support");
    }
    // A required extension the loader does handle is fine.
    fs::path ok = editedCornell("strength", [](nlohmann::json& j) { j["extensionsRequired"] = {"KHR_materials_emissive_strength"}; }, true);
    EXPECT_EQ(loadGltf(ok).triangleCount(), 32u);
    // EXT_meshopt_compression is decoded (tests/scene/MeshoptTest.cpp); listed with no compressed view, every
    // view is copied through and the file loads as it would without it.
    fs::path meshopt = editedCornell("meshopt", [](nlohmann::json& j) {
        j["extensionsUsed"].push_back("EXT_meshopt_compression");
        j["extensionsRequired"] = {"EXT_meshopt_compression"};
    }, true);
    EXPECT_EQ(loadGltf(meshopt).triangleCount(), 32u);
}

TEST(Mesh, OtherBadInput) {
    EXPECT_EQ(errorOf([] { loadGltf("/nonexistent/box.gltf"); }), "glTF '/nonexistent/box.gltf': file not found");
    fs::path dir = tempDir("gltf_bad");
    writeTextFile(dir / "broken.gltf", "{ not json");
    EXPECT_CONTAINS(errorOf([&] { loadGltf(dir / "broken.gltf"); }), "not valid JSON");
    writeTextFile(dir / "huge.gltf", R"({"asset": {"version": "2.0"}, "accessors": [{"count": 1, "max": [1e400]}]})");
    EXPECT_CONTAINS(errorOf([&] { loadGltf(dir / "huge.gltf"); }), "accessors[0].max[0]: the number '1e400' is out of range");
    writeTextFile(dir / "broken.glb", "glTF but not really");
    EXPECT_CONTAINS(errorOf([&] { loadGltf(dir / "broken.glb"); }), "glTF '" + (dir / "broken.glb").string() + "': not a GLB file");
    fs::path oob = editedCornell("oob", [](nlohmann::json& j) { j["accessors"][0]["count"] = 100000; }, true);
    EXPECT_CONTAINS(errorOf([&] { loadGltf(oob); }), "reads past the end of buffer");
}

// Indices and sizes the file gets wrong are errors naming the accessor, not std::out_of_range, a length_error or a
// wrapped-around bounds check (found by fuzzing, see fuzz/).
TEST(Mesh, AccessorIndicesAndSizesFromTheFileAreChecked) {
    auto errorWith = [](const std::string& name, const std::function<void(nlohmann::json&)>& edit) {
        fs::path p = editedCornell(name, edit, true);
        return errorOf([&] { loadGltf(p); });
    };
    EXPECT_CONTAINS(errorWith("position99", [](nlohmann::json& j) { j["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 99; }),
                    "accessor 99 (POSITION) does not exist");
    EXPECT_CONTAINS(errorWith("normal99", [](nlohmann::json& j) { j["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 99; }),
                    "accessor 99 (NORMAL) does not exist");
    // tinygltf itself refuses a missing indices accessor; still a ghost::Error ("cannot load (...)").
    EXPECT_CONTAINS(errorWith("indices99", [](nlohmann::json& j) { j["meshes"][0]["primitives"][0]["indices"] = 99; }),
                    "cannot load");
    // count * stride wraps around 2^64: the old end-of-data check passed and std::vector(count) threw length_error.
    EXPECT_CONTAINS(errorWith("count2p62", [](nlohmann::json& j) { j["accessors"][0]["count"] = uint64_t(1) << 62; }),
                    "accessor 0 reads past the end of buffer 0");
    EXPECT_CONTAINS(errorWith("viewoffset", [](nlohmann::json& j) { j["bufferViews"][0]["byteOffset"] = uint64_t(1) << 63; }),
                    "buffer view 0 (bytes 9223372036854775808 + ");
}
