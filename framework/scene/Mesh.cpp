// Mesh: glTF 2.0 -> world-space indexed triangles and factor-only materials.
#include "scene/Mesh.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstring>

#include "core/Error.h"
#include "core/File.h"
#include "core/JsonReader.h"
#include "core/Log.h"
#include "scene/GltfMeshopt.h"
#include "scene/TinyGltf.h"

namespace ghost {

namespace fs = std::filesystem;

Bounds3f TriangleMesh::bounds() const {
    Bounds3f b;
    for (const Vertex& v : vertices) b.expand(v.position);
    return b;
}

void TriangleMesh::append(const TriangleMesh& o) {
    const uint32_t vOffset = uint32_t(vertices.size()), mOffset = uint32_t(materials.size());
    vertices.insert(vertices.end(), o.vertices.begin(), o.vertices.end());
    for (uint32_t i : o.indices) indices.push_back(i + vOffset);
    for (uint32_t m : o.materialIds) materialIds.push_back(m + mOffset);
    materials.insert(materials.end(), o.materials.begin(), o.materials.end());
    materialDoubleSided.insert(materialDoubleSided.end(), o.materialDoubleSided.begin(), o.materialDoubleSided.end());
}

const std::vector<std::string>& supportedGltfExtensions() {
    // Material extensions whose absence changes only shading details; emissive strength is applied.
    // EXT_meshopt_compression is decoded before tinygltf reads the file (scene/GltfMeshopt.h); KHR_mesh_quantization
    // allows integer positions, normals and texture coordinates, which the loader converts.
    static const std::vector<std::string> kSupported = {"KHR_materials_emissive_strength", "KHR_materials_ior",
                                                        "KHR_materials_specular", "KHR_mesh_quantization",
                                                        "EXT_meshopt_compression"};
    return kSupported;
}

namespace {

// Images are never decoded; the callback keeps tinygltf from asking for stb.
bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
    return true;
}

// Buffers of a .gltf that point to files must exist; say which one is missing before tinygltf does.
void checkExternalBuffers(const nlohmann::json& j, const fs::path& path, const std::string& pre) {
    if (!j.is_object() || !j.contains("buffers") || !j["buffers"].is_array()) return;
    for (size_t i = 0; i < j["buffers"].size(); ++i) {
        const auto& b = j["buffers"][i];
        if (!b.is_object() || !b.contains("uri") || !b["uri"].is_string()) continue;
        std::string uri = b["uri"].get<std::string>();
        if (uri.rfind("data:", 0) == 0) continue;
        fs::path file = path.parent_path() / uri;
        if (!fs::exists(file))
            fail(pre, "glTF '", path.string(), "': buffers[", i, "] refers to '", uri, "', which is missing (looked for '",
                 file.string(), "')");
    }
}

float4x4 nodeMatrix(const tinygltf::Node& n) {
    if (n.matrix.size() == 16) {
        float4x4 m;  // glTF matrices are column-major
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) m.m[r][c] = float(n.matrix[size_t(c * 4 + r)]);
        return m;
    }
    float4x4 T, R, S;
    if (n.translation.size() == 3)
        T = float4x4::translate({float(n.translation[0]), float(n.translation[1]), float(n.translation[2])});
    if (n.scale.size() == 3) S = float4x4::scale({float(n.scale[0]), float(n.scale[1]), float(n.scale[2])});
    if (n.rotation.size() == 4) {
        // Unit quaternion (x, y, z, w) to a rotation matrix.
        float x = float(n.rotation[0]), y = float(n.rotation[1]), z = float(n.rotation[2]), w = float(n.rotation[3]);
        R.m[0][0] = 1 - 2 * (y * y + z * z), R.m[0][1] = 2 * (x * y - z * w), R.m[0][2] = 2 * (x * z + y * w);
        R.m[1][0] = 2 * (x * y + z * w), R.m[1][1] = 1 - 2 * (x * x + z * z), R.m[1][2] = 2 * (y * z - x * w);
        R.m[2][0] = 2 * (x * z - y * w), R.m[2][1] = 2 * (y * z + x * w), R.m[2][2] = 1 - 2 * (x * x + y * y);
    }
    return T * R * S;
}

// Bytes of one component of an accessor's type (0 for a type glTF does not define).
size_t componentBytes(int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
        default: return 0;
    }
}

struct Loader {
    const tinygltf::Model& model;
    std::string where;  // "glTF 'file'"
    bool quantized;     // KHR_mesh_quantization in extensionsUsed: integer attribute types are allowed
    TriangleMesh out;

    const tinygltf::Accessor& accessor(int index, const char* what) const {
        if (index < 0 || size_t(index) >= model.accessors.size())
            fail(where, ": accessor ", index, " (", what, ") does not exist (the file has ", model.accessors.size(), ")");
        return model.accessors[size_t(index)];
    }

    // Byte pointer and stride of an accessor's elements, checked against its buffer view and buffer (without
    // overflow: offsets and counts come from the file).
    const uint8_t* accessorData(int index, size_t elementSize, size_t& stride, size_t& count) const {
        const tinygltf::Accessor& a = accessor(index, "data");
        if (a.sparse.isSparse) fail(where, ": accessor ", index, " is sparse; sparse accessors are not supported");
        if (a.bufferView < 0 || size_t(a.bufferView) >= model.bufferViews.size())
            fail(where, ": accessor ", index, " has no buffer view");
        const tinygltf::BufferView& view = model.bufferViews[size_t(a.bufferView)];
        if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size())
            fail(where, ": buffer view ", a.bufferView, " refers to a missing buffer");
        const tinygltf::Buffer& buffer = model.buffers[size_t(view.buffer)];
        stride = view.byteStride ? view.byteStride : elementSize;
        count = a.count;
        const size_t size = buffer.data.size();
        if (view.byteOffset > size || view.byteLength > size - view.byteOffset)
            fail(where, ": buffer view ", a.bufferView, " (bytes ", view.byteOffset, " + ", view.byteLength,
                 ") reaches past the end of buffer ", view.buffer, " (", size, " bytes)");
        const size_t avail = a.byteOffset <= view.byteLength ? view.byteLength - a.byteOffset : 0;
        if (a.byteOffset > view.byteLength ||
            (count > 0 && (elementSize > avail || (count - 1) > (avail - elementSize) / stride)))
            fail(where, ": accessor ", index, " reads past the end of buffer ", view.buffer, " (", size, " bytes)");
        return buffer.data.data() + view.byteOffset + a.byteOffset;
    }

    // An attribute of `components` floats per element: float, or under KHR_mesh_quantization signed or unsigned
    // byte or short, normalized (to [-1, 1] or [0, 1]) or not (node transforms then carry the dequantization).
    // (TEXCOORD may also be normalized unsigned byte or short in core glTF: `coreNormalized`.)
    std::vector<float> readAttribute(int index, int components, const char* what, bool coreNormalized = false) const {
        const tinygltf::Accessor& a = accessor(index, what);
        const int type = components == 2 ? TINYGLTF_TYPE_VEC2 : TINYGLTF_TYPE_VEC3;
        const int ct = a.componentType;
        const size_t size = ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT ? 0 : componentBytes(ct);
        const bool coreOk = coreNormalized && a.normalized &&
                            (ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
        if (a.type != type || size == 0 || (size != 4 && !quantized && !coreOk))
            fail(where, ": accessor ", index, " (", what, ") must hold float VEC", components, " values",
                 quantized ? " or byte / short ones (KHR_mesh_quantization)"
                           : " (byte and short components need KHR_mesh_quantization, which the file does not use)");
        size_t stride, count;
        const uint8_t* p = accessorData(index, size * size_t(components), stride, count);
        std::vector<float> v(count * size_t(components));
        for (size_t i = 0; i < count; ++i)
            for (int c = 0; c < components; ++c) {
                const uint8_t* e = p + i * stride + size_t(c) * size;
                float x;
                switch (ct) {
                    case TINYGLTF_COMPONENT_TYPE_FLOAT: std::memcpy(&x, e, 4); break;
                    case TINYGLTF_COMPONENT_TYPE_BYTE: {
                        int8_t b;
                        std::memcpy(&b, e, 1);
                        x = a.normalized ? std::max(float(b) / 127.f, -1.f) : float(b);
                        break;
                    }
                    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: x = a.normalized ? float(e[0]) / 255.f : float(e[0]); break;
                    case TINYGLTF_COMPONENT_TYPE_SHORT: {
                        int16_t h;
                        std::memcpy(&h, e, 2);
                        x = a.normalized ? std::max(float(h) / 32767.f, -1.f) : float(h);
                        break;
                    }
                    default: {
                        uint16_t h;
                        std::memcpy(&h, e, 2);
                        x = a.normalized ? float(h) / 65535.f : float(h);
                    }
                }
                v[i * size_t(components) + size_t(c)] = x;
            }
        return v;
    }

    std::vector<float3> readVec3(int index, const char* what) const {
        const std::vector<float> f = readAttribute(index, 3, what);
        std::vector<float3> v(f.size() / 3);
        for (size_t i = 0; i < v.size(); ++i) v[i] = {f[3 * i], f[3 * i + 1], f[3 * i + 2]};
        return v;
    }

    std::vector<float2> readUv(int index) const {
        const tinygltf::Accessor& a = accessor(index, "TEXCOORD_0");
        if (a.type != TINYGLTF_TYPE_VEC2) return {};
        const std::vector<float> f = readAttribute(index, 2, "TEXCOORD_0", true);
        std::vector<float2> v(f.size() / 2);
        for (size_t i = 0; i < v.size(); ++i) v[i] = {f[2 * i], f[2 * i + 1]};
        return v;
    }

    std::vector<uint32_t> readIndices(int index) const {
        const tinygltf::Accessor& a = accessor(index, "indices");
        const bool isUnsigned = a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
                                a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
        const size_t size = componentBytes(a.componentType);
        if (!isUnsigned || a.type != TINYGLTF_TYPE_SCALAR)
            fail(where, ": accessor ", index, " (indices) must hold unsigned byte, short or int scalars");
        size_t stride, count;
        const uint8_t* p = accessorData(index, size, stride, count);
        std::vector<uint32_t> v(count);
        for (size_t i = 0; i < count; ++i) {
            const uint8_t* e = p + i * stride;
            if (size == 1) v[i] = e[0];
            else if (size == 2) { uint16_t s; std::memcpy(&s, e, 2); v[i] = s; }
            else std::memcpy(&v[i], e, 4);
        }
        return v;
    }

    void readMaterials() {
        for (const tinygltf::Material& m : model.materials) {
            Material mat;
            const auto& pbr = m.pbrMetallicRoughness;
            if (pbr.baseColorFactor.size() >= 3)
                mat.baseColor = {float(pbr.baseColorFactor[0]), float(pbr.baseColorFactor[1]), float(pbr.baseColorFactor[2])};
            mat.metallic = float(pbr.metallicFactor);
            mat.roughness = float(pbr.roughnessFactor);
            float strength = 1.f;
            if (auto it = m.extensions.find("KHR_materials_emissive_strength"); it != m.extensions.end())
                if (it->second.Has("emissiveStrength") && it->second.Get("emissiveStrength").IsNumber())
                    strength = float(it->second.Get("emissiveStrength").GetNumberAsDouble());
            if (m.emissiveFactor.size() == 3)
                mat.emission = float3{float(m.emissiveFactor[0]), float(m.emissiveFactor[1]), float(m.emissiveFactor[2])} *
                               strength;
            out.materials.push_back(mat);
            out.materialDoubleSided.push_back(m.doubleSided ? 1 : 0);
        }
        out.materials.push_back(Material{});  // the default material, for primitives without one
        out.materialDoubleSided.push_back(0);
    }

    void addPrimitive(const tinygltf::Primitive& prim, const float4x4& M, size_t meshIndex) {
        if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) {
            log::warn(where, ": mesh ", meshIndex, " has a primitive of mode ", prim.mode, " (not triangles), skipped");
            return;
        }
        auto pos = prim.attributes.find("POSITION");
        if (pos == prim.attributes.end()) fail(where, ": mesh ", meshIndex, " has a primitive without POSITION");
        std::vector<float3> P = readVec3(pos->second, "POSITION");
        std::vector<float3> N;
        if (auto n = prim.attributes.find("NORMAL"); n != prim.attributes.end()) N = readVec3(n->second, "NORMAL");
        std::vector<float2> UV;
        if (auto t = prim.attributes.find("TEXCOORD_0"); t != prim.attributes.end()) UV = readUv(t->second);
        std::vector<uint32_t> I;
        if (prim.indices >= 0) {
            I = readIndices(prim.indices);
        } else {
            I.resize(P.size());
            for (size_t i = 0; i < I.size(); ++i) I[i] = uint32_t(i);
        }
        if (I.size() % 3 != 0) fail(where, ": mesh ", meshIndex, " has an index count not divisible by 3");
        for (uint32_t i : I)
            if (i >= P.size()) fail(where, ": mesh ", meshIndex, " has index ", i, " past its ", P.size(), " vertices");

        // Transform to world space; normals by the inverse transpose; mirror transforms flip the winding.
        const float4x4 normalM = M.inverse().transposed();
        const bool flip = dot(cross(M.transformVector({1, 0, 0}), M.transformVector({0, 1, 0})), M.transformVector({0, 0, 1})) < 0;
        const uint32_t base = uint32_t(out.vertices.size());
        for (size_t i = 0; i < P.size(); ++i) {
            Vertex v;
            v.position = M.transformPoint(P[i]);
            if (i < N.size()) {
                float3 n = normalM.transformVector(N[i]);
                v.normal = length(n) > 0 ? normalize(n) : float3{0, 1, 0};
            }
            if (i < UV.size()) v.u = UV[i].x, v.v = UV[i].y;
            out.vertices.push_back(v);
        }
        const uint32_t material =
            prim.material >= 0 && size_t(prim.material) < model.materials.size() ? uint32_t(prim.material)
                                                                                 : uint32_t(model.materials.size());
        for (size_t t = 0; t < I.size(); t += 3) {
            uint32_t a = base + I[t], b = base + I[t + 1], c = base + I[t + 2];
            if (flip) std::swap(b, c);
            out.indices.insert(out.indices.end(), {a, b, c});
            out.materialIds.push_back(material);
            if (N.empty()) {
                // No normals in the file: use the face normal on each corner (last writer wins on shared vertices).
                float3 n = cross(out.vertices[b].position - out.vertices[a].position,
                                 out.vertices[c].position - out.vertices[a].position);
                if (length(n) > 0) n = normalize(n);
                out.vertices[a].normal = out.vertices[b].normal = out.vertices[c].normal = n;
            }
        }
    }

    void visit(int nodeIndex, const float4x4& parent, int depth) {
        if (nodeIndex < 0 || size_t(nodeIndex) >= model.nodes.size()) fail(where, ": node ", nodeIndex, " does not exist");
        if (depth > 256) fail(where, ": node hierarchy deeper than 256 levels (a cycle?)");
        const tinygltf::Node& node = model.nodes[size_t(nodeIndex)];
        const float4x4 M = parent * nodeMatrix(node);
        if (node.mesh >= 0) {
            if (size_t(node.mesh) >= model.meshes.size()) fail(where, ": node ", nodeIndex, " refers to a missing mesh");
            for (const tinygltf::Primitive& prim : model.meshes[size_t(node.mesh)].primitives)
                addPrimitive(prim, M, size_t(node.mesh));
        }
        for (int child : node.children) visit(child, M, depth + 1);
    }
};

}  // namespace

TriangleMesh loadGltf(const fs::path& path, const float4x4& transform, const std::string& context) {
    const std::string pre = context.empty() ? "" : context + ": ";
    const std::string where = pre + "glTF '" + path.string() + "'";
    if (!fs::exists(path)) fail(where, ": file not found");
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    if (ext != ".gltf" && ext != ".glb") fail(where, ": expected a .gltf or .glb file");
    // Our own read of the container and the JSON first: numbers beyond a double, missing external buffers and a
    // damaged GLB are named here, and meshopt-compressed files are decoded into an in-memory GLB.
    const bool glb = ext == ".glb";
    const GltfSource source = readGltfSource(path, glb, where);
    if (!glb) checkExternalBuffers(source.json, path, pre);

    // Required extensions change how the data must be read: refuse those this loader does not implement, before
    // tinygltf reads buffers (it would fail on them with a message about byte lengths).
    if (source.json.is_object() && source.json.contains("extensionsRequired") && source.json["extensionsRequired"].is_array()) {
        for (const auto& required : source.json["extensionsRequired"]) {
            const std::string e = required.is_string() ? required.get<std::string>() : required.dump();
            const auto& supported = supportedGltfExtensions();
            if (std::find(supported.begin(), supported.end(), e) == supported.end()) {
                std::string list;
                for (const auto& name : supported) list += (list.empty() ? "" : ", ") + name;
                fail(where, ": requires extension '", e, "', which this loader does not support (supported: ", list, ")");
            }
        }
    }

    tinygltf::TinyGLTF gltf;
    gltf.SetImageLoader(&skipImage, nullptr);
    tinygltf::Model model;
    std::string err, warn;
    bool ok;
    if (usesMeshoptCompression(source.json)) {
        const std::vector<uint8_t> decoded = decodeMeshoptToGlb(source, path.parent_path(), where);
        ok = gltf.LoadBinaryFromMemory(&model, &err, &warn, decoded.data(), unsigned(decoded.size()),
                                       path.parent_path().string());
    } else {  // the bytes readGltfSource holds: the file is read once
        const auto* data = reinterpret_cast<const unsigned char*>(source.bytes.data());
        ok = glb ? gltf.LoadBinaryFromMemory(&model, &err, &warn, data, unsigned(source.bytes.size()),
                                             path.parent_path().string())
                 : gltf.LoadASCIIFromString(&model, &err, &warn, source.bytes.data(), unsigned(source.bytes.size()),
                                            path.parent_path().string());
    }
    if (!ok) {
        while (!err.empty() && err.back() == '\n') err.pop_back();
        fail(where, ": cannot load (", err.empty() ? "unknown error" : err, ")");
    }

    const bool quantized = std::find(model.extensionsUsed.begin(), model.extensionsUsed.end(), "KHR_mesh_quantization") !=
                           model.extensionsUsed.end();
    Loader loader{model, where, quantized, {}};
    loader.readMaterials();
    if (!model.scenes.empty()) {
        const size_t s = model.defaultScene >= 0 && size_t(model.defaultScene) < model.scenes.size() ? size_t(model.defaultScene) : 0;
        for (int n : model.scenes[s].nodes) loader.visit(n, transform, 0);
    } else {
        // No scene: every node that is nobody's child is a root.
        std::vector<bool> isChild(model.nodes.size(), false);
        for (const auto& n : model.nodes)
            for (int c : n.children)
                if (c >= 0 && size_t(c) < isChild.size()) isChild[size_t(c)] = true;
        for (size_t n = 0; n < model.nodes.size(); ++n)
            if (!isChild[n]) loader.visit(int(n), transform, 0);
    }
    if (loader.out.triangleCount() == 0) log::warn(where, ": no triangles");
    return std::move(loader.out);
}

}  // namespace ghost
