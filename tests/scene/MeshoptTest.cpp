// MeshoptTest: glTF files compressed with EXT_meshopt_compression (gltfpack's output) and quantized with
// KHR_mesh_quantization, written by the test itself with meshoptimizer's encoders, load to the triangles of the
// uncompressed source. Before the decoder, tinygltf refused such files ("Invalid byteLength").
#include <gtest/gtest.h>
#include <meshoptimizer.h>

#include <cmath>
#include <cstring>

#include "TestUtil.h"
#include "core/File.h"
#include "scene/GltfMeshopt.h"
#include "scene/Mesh.h"

using namespace ghost;
using namespace ghost::test;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A 9 x 9 height field: 81 vertices, 128 triangles, smooth normals.
struct SourceMesh {
    std::vector<float> positions;  // xyz
    std::vector<float> normals;    // xyz, unit
    std::vector<uint32_t> indices;
};

SourceMesh heightField() {
    SourceMesh m;
    const int n = 9;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const float x = float(i) / 8.f - 0.5f, z = float(j) / 8.f - 0.5f;
            const float y = 0.2f * std::sin(6.f * x) * std::cos(4.f * z);
            m.positions.insert(m.positions.end(), {x, y, z});
            // Normal of y = f(x, z): (-df/dx, 1, -df/dz), normalized.
            const float dx = 1.2f * std::cos(6.f * x) * std::cos(4.f * z), dz = -0.8f * std::sin(6.f * x) * std::sin(4.f * z);
            const float len = std::sqrt(dx * dx + 1.f + dz * dz);
            m.normals.insert(m.normals.end(), {-dx / len, 1.f / len, -dz / len});
        }
    for (int j = 0; j + 1 < n; ++j)
        for (int i = 0; i + 1 < n; ++i) {
            const uint32_t a = uint32_t(j * n + i), b = a + 1, c = a + uint32_t(n), d = c + 1;
            m.indices.insert(m.indices.end(), {a, c, b, b, c, d});
        }
    return m;
}

// Appends `bytes` to `bin` at a 4-byte boundary; returns its offset.
size_t append(std::vector<uint8_t>& bin, const void* bytes, size_t size) {
    while (bin.size() % 4 != 0) bin.push_back(0);
    const size_t at = bin.size();
    bin.insert(bin.end(), static_cast<const uint8_t*>(bytes), static_cast<const uint8_t*>(bytes) + size);
    return at;
}

struct Compressed {
    json doc;
    std::vector<uint8_t> bin;
};

// gltfpack's layout: buffer 0 (the GLB chunk) holds the compressed streams, buffer 1 is the empty fallback the
// views nominally point into. Positions: float (ATTRIBUTES) or, `quantizePositions`, uint16 with the node's
// scale and translation as the dequantization. Normals: 8-bit octahedral (filter OCTAHEDRAL, normalized bytes
// under KHR_mesh_quantization). Indices: TRIANGLES.
Compressed compress(const SourceMesh& m, bool quantizePositions) {
    Compressed c;
    const size_t vertexCount = m.positions.size() / 3;
    json views = json::array(), accessors = json::array();
    size_t fallbackOffset = 0;
    auto addView = [&](const std::vector<uint8_t>& raw, size_t count, size_t stride, const char* mode, const char* filter,
                       int target) {
        std::vector<uint8_t> encoded;
        if (std::string(mode) == "ATTRIBUTES") {
            encoded.resize(meshopt_encodeVertexBufferBound(count, stride));
            encoded.resize(meshopt_encodeVertexBuffer(encoded.data(), encoded.size(), raw.data(), count, stride));
        } else {
            std::vector<uint32_t> idx(count);
            std::memcpy(idx.data(), raw.data(), count * 4);
            encoded.resize(meshopt_encodeIndexBufferBound(count, vertexCount));
            encoded.resize(meshopt_encodeIndexBuffer(encoded.data(), encoded.size(), idx.data(), count));
        }
        const size_t at = append(c.bin, encoded.data(), encoded.size());
        json ext = {{"buffer", 0}, {"byteOffset", at}, {"byteLength", encoded.size()}, {"byteStride", stride},
                    {"count", count}, {"mode", mode}};
        if (filter) ext["filter"] = filter;
        json v = {{"buffer", 1}, {"byteOffset", fallbackOffset}, {"byteLength", raw.size()}, {"target", target},
                  {"extensions", {{"EXT_meshopt_compression", ext}}}};
        if (std::string(mode) == "ATTRIBUTES") v["byteStride"] = stride;
        fallbackOffset += (raw.size() + 3) & ~size_t(3);
        views.push_back(v);
        return views.size() - 1;
    };

    json node = {{"mesh", 0}};
    std::vector<uint8_t> pos;
    size_t posView;
    if (quantizePositions) {
        // uint16 per component over the cube [-0.5, 0.5]^3 (padded to 8 bytes per vertex): one scale for every
        // axis, as gltfpack does, so that the normals need no change.
        const float lo[3] = {-0.5f, -0.5f, -0.5f}, hi[3] = {0.5f, 0.5f, 0.5f};
        pos.resize(vertexCount * 8, 0);
        for (size_t i = 0; i < vertexCount; ++i)
            for (int k = 0; k < 3; ++k) {
                const float t = (m.positions[3 * i + size_t(k)] - lo[k]) / (hi[k] - lo[k]);
                const uint16_t q = uint16_t(std::lround(std::clamp(t, 0.f, 1.f) * 65535.f));
                std::memcpy(&pos[i * 8 + size_t(k) * 2], &q, 2);
            }
        posView = addView(pos, vertexCount, 8, "ATTRIBUTES", nullptr, 34962);
        accessors.push_back({{"bufferView", posView}, {"componentType", 5123}, {"count", vertexCount}, {"type", "VEC3"},
                             {"min", {0, 0, 0}}, {"max", {65535, 65535, 65535}}});
        node["translation"] = {lo[0], lo[1], lo[2]};
        node["scale"] = {(hi[0] - lo[0]) / 65535.f, (hi[1] - lo[1]) / 65535.f, (hi[2] - lo[2]) / 65535.f};
    } else {
        pos.resize(vertexCount * 12);
        std::memcpy(pos.data(), m.positions.data(), pos.size());
        posView = addView(pos, vertexCount, 12, "ATTRIBUTES", nullptr, 34962);
        accessors.push_back({{"bufferView", posView}, {"componentType", 5126}, {"count", vertexCount}, {"type", "VEC3"},
                             {"min", {-0.5, -0.2, -0.5}}, {"max", {0.5, 0.2, 0.5}}});
    }
    std::vector<float> n4;
    for (size_t i = 0; i < vertexCount; ++i)
        n4.insert(n4.end(), {m.normals[3 * i], m.normals[3 * i + 1], m.normals[3 * i + 2], 0.f});
    std::vector<uint8_t> nrm(vertexCount * 4);
    meshopt_encodeFilterOct(nrm.data(), vertexCount, 4, 8, n4.data());
    const size_t nrmView = addView(nrm, vertexCount, 4, "ATTRIBUTES", "OCTAHEDRAL", 34962);
    accessors.push_back({{"bufferView", nrmView}, {"componentType", 5120}, {"normalized", true}, {"count", vertexCount},
                         {"type", "VEC3"}});
    std::vector<uint8_t> idx(m.indices.size() * 4);
    std::memcpy(idx.data(), m.indices.data(), idx.size());
    const size_t idxView = addView(idx, m.indices.size(), 4, "TRIANGLES", nullptr, 34963);
    accessors.push_back({{"bufferView", idxView}, {"componentType", 5125}, {"count", m.indices.size()}, {"type", "SCALAR"}});

    c.doc = {{"asset", {{"version", "2.0"}, {"generator", "MeshoptTest"}}},
             {"extensionsUsed", {"EXT_meshopt_compression", "KHR_mesh_quantization"}},
             {"extensionsRequired", {"EXT_meshopt_compression", "KHR_mesh_quantization"}},
             {"buffers", {{{"byteLength", c.bin.size()}},
                          {{"byteLength", fallbackOffset}, {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}}}},
             {"bufferViews", views},
             {"accessors", accessors},
             {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}}}, {"indices", 2}}}}}}},
             {"nodes", {node}},
             {"scenes", {{{"nodes", {0}}}}},
             {"scene", 0}};
    return c;
}

void writeBytes(const fs::path& path, const std::vector<uint8_t>& bytes) {
    writeTextFile(path, std::string(bytes.begin(), bytes.end()));
}

// The loaded triangles against the source: same indices, positions within `positionTolerance`, normals within
// the 8-bit octahedral encoding's error.
void expectSameTriangles(const TriangleMesh& mesh, const SourceMesh& m, float positionTolerance) {
    ASSERT_EQ(mesh.vertices.size(), m.positions.size() / 3);
    ASSERT_EQ(mesh.indices.size(), m.indices.size());
    for (size_t i = 0; i < m.indices.size(); ++i) ASSERT_EQ(mesh.indices[i], m.indices[i]) << "index " << i;
    float maxPos = 0.f, maxNormal = 0.f;
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        const float3 p = mesh.vertices[i].position, n = mesh.vertices[i].normal;
        maxPos = std::max({maxPos, std::abs(p.x - m.positions[3 * i]), std::abs(p.y - m.positions[3 * i + 1]),
                           std::abs(p.z - m.positions[3 * i + 2])});
        maxNormal = std::max({maxNormal, std::abs(n.x - m.normals[3 * i]), std::abs(n.y - m.normals[3 * i + 1]),
                              std::abs(n.z - m.normals[3 * i + 2])});
    }
    EXPECT_LE(maxPos, positionTolerance);
    EXPECT_LE(maxNormal, 0.03f) << "8-bit octahedral normals";
    EXPECT_GT(maxNormal, 0.f) << "the normals went through the lossy filter";
}

}  // namespace

TEST(Meshopt, CompressedGlbDecodesToTheSourceTriangles) {
    const SourceMesh m = heightField();
    fs::path dir = tempDir("meshopt");
    Compressed c = compress(m, false);
    writeBytes(dir / "packed.glb", writeGlb(c.doc, c.bin));
    // The vertex codec is lossless: float positions come back bit for bit.
    expectSameTriangles(loadGltf(dir / "packed.glb"), m, 0.f);
}

TEST(Meshopt, QuantizedPositionsAreDequantizedByTheNodeTransform) {
    const SourceMesh m = heightField();
    fs::path dir = tempDir("meshopt_q");
    Compressed c = compress(m, true);
    writeBytes(dir / "quantized.glb", writeGlb(c.doc, c.bin));
    // 16 bits over 1 unit: half a step is 7.6e-6; float rounding of the node transform adds a little.
    expectSameTriangles(loadGltf(dir / "quantized.glb"), m, 2e-5f);
}

TEST(Meshopt, GltfWithAnExternalCompressedBufferDecodes) {
    const SourceMesh m = heightField();
    fs::path dir = tempDir("meshopt_gltf");
    Compressed c = compress(m, false);
    writeBytes(dir / "packed.bin", c.bin);
    c.doc["buffers"][0]["uri"] = "packed.bin";
    writeTextFile(dir / "packed.gltf", c.doc.dump(1));
    expectSameTriangles(loadGltf(dir / "packed.gltf"), m, 0.f);
}

TEST(Meshopt, BadCompressedFilesNameTheViewAndWhatWasExpected) {
    const SourceMesh m = heightField();
    fs::path dir = tempDir("meshopt_bad");
    const auto where = [&](const char* name) { return "glTF '" + (dir / name).string() + "': "; };

    // Compressed data cut short: the decoder's failure names the view.
    Compressed c = compress(m, false);
    c.doc["bufferViews"][0]["extensions"]["EXT_meshopt_compression"]["byteLength"] = 20;
    writeBytes(dir / "short.glb", writeGlb(c.doc, c.bin));
    std::string e = errorOf([&] { loadGltf(dir / "short.glb"); });
    EXPECT_CONTAINS(e, where("short.glb") + "bufferViews[0].extensions.EXT_meshopt_compression: the compressed data "
                                            "does not decode");

    // A stream past the end of its buffer.
    c = compress(m, false);
    c.doc["bufferViews"][2]["extensions"]["EXT_meshopt_compression"]["byteOffset"] = 1 << 20;
    writeBytes(dir / "past.glb", writeGlb(c.doc, c.bin));
    EXPECT_CONTAINS(errorOf([&] { loadGltf(dir / "past.glb"); }),
                    where("past.glb") + "bufferViews[2].extensions.EXT_meshopt_compression: bytes [1048576, ");

    // An unknown mode, and a count that would ask for terabytes.
    c = compress(m, false);
    c.doc["bufferViews"][1]["extensions"]["EXT_meshopt_compression"]["mode"] = "VERTICES";
    writeBytes(dir / "mode.glb", writeGlb(c.doc, c.bin));
    EXPECT_CONTAINS(errorOf([&] { loadGltf(dir / "mode.glb"); }),
                    "bufferViews[1].extensions.EXT_meshopt_compression.mode: 'VERTICES' (expected ATTRIBUTES, TRIANGLES or INDICES)");
    c = compress(m, false);
    c.doc["bufferViews"][0]["extensions"]["EXT_meshopt_compression"]["count"] = uint64_t(1) << 40;
    writeBytes(dir / "huge.glb", writeGlb(c.doc, c.bin));
    EXPECT_CONTAINS(errorOf([&] { loadGltf(dir / "huge.glb"); }), "is not a decodable size");

    // Another required extension is named before any buffer is read.
    c = compress(m, false);
    c.doc["extensionsRequired"].push_back("KHR_draco_mesh_compression");
    writeBytes(dir / "draco.glb", writeGlb(c.doc, c.bin));
    EXPECT_CONTAINS(errorOf([&] { loadGltf(dir / "draco.glb"); }),
                    where("draco.glb") + "requires extension 'KHR_draco_mesh_compression', which this loader does not support");

    // Integer positions without KHR_mesh_quantization are refused with the reason.
    c = compress(m, true);
    c.doc["extensionsUsed"] = {"EXT_meshopt_compression"};
    c.doc["extensionsRequired"] = {"EXT_meshopt_compression"};
    writeBytes(dir / "unquantized.glb", writeGlb(c.doc, c.bin));
    EXPECT_CONTAINS(errorOf([&] { loadGltf(dir / "unquantized.glb"); }),
                    "accessor 0 (POSITION) must hold float VEC3 values (byte and short components need KHR_mesh_quantization");

    // A number beyond a double in a GLB's JSON chunk is named by its key path (tinygltf aborted on it).
    c = compress(m, false);
    std::string text = c.doc.dump();
    const std::string from = "\"min\":[-0.5,-0.2,-0.5]";
    ASSERT_NE(text.find(from), std::string::npos) << text;
    text.replace(text.find(from), from.size(), "\"min\":[-1e999,-0.2,-0.5]");
    writeBytes(dir / "overflow.glb", writeGlb(text, c.bin));
    EXPECT_CONTAINS(errorOf([&] { loadGltf(dir / "overflow.glb"); }), where("overflow.glb") + "accessors[0].min[0]");
}
