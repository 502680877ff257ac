// GltfWriter: glTF JSON + binary buffer assembly.
#include "GltfWriter.h"

#include <nlohmann/json.hpp>

#include <cstring>

#include "core/File.h"

namespace ghost::gen {

int GltfWriter::addMaterial(const std::string& name, float3 baseColor, float roughness, float metallic, float3 emission) {
    mMaterials.push_back({name, baseColor, emission, roughness, metallic});
    mParts.emplace_back();
    return int(mMaterials.size()) - 1;
}

void GltfWriter::addQuad(float3 c, float3 u, float3 v, int material) {
    Part& p = mParts.at(size_t(material));
    const float3 n = normalize(cross(u, v));
    const uint32_t base = uint32_t(p.positions.size());
    const float3 h = u * 0.5f, k = v * 0.5f;
    for (float3 q : {c - h - k, c + h - k, c + h + k, c - h + k}) p.positions.push_back(q), p.normals.push_back(n);
    p.indices.insert(p.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}

void GltfWriter::addBox(float3 lo, float3 hi, int material) {
    const float3 c = (lo + hi) * 0.5f, d = hi - lo;
    const float3 X{d.x, 0, 0}, Y{0, d.y, 0}, Z{0, 0, d.z};
    // Each face: cross(u, v) points outward.
    addQuad(c + X * 0.5f, Y, Z, material);       // +x: cross(Y, Z) = +X
    addQuad(c - X * 0.5f, Z, Y, material);       // -x
    addQuad(c + Y * 0.5f, Z, X, material);       // +y: cross(Z, X) = +Y
    addQuad(c - Y * 0.5f, X, Z, material);       // -y
    addQuad(c + Z * 0.5f, X, Y, material);       // +z: cross(X, Y) = +Z
    addQuad(c - Z * 0.5f, Y, X, material);       // -z
}

std::string GltfWriter::buildJson(const std::string& bufferUri, std::vector<uint8_t>& bin) const {
    using nlohmann::json;
    auto append = [&](const void* data, size_t size) {
        size_t offset = bin.size();
        bin.resize(offset + size);
        std::memcpy(bin.data() + offset, data, size);
        while (bin.size() % 4) bin.push_back(0);
        return offset;
    };
    json j;
    j["asset"] = {{"version", "2.0"}, {"generator", "ghost-scene-gen"}};
    json materials = json::array(), meshes = json::array(), accessors = json::array(), views = json::array();
    json children = json::array();
    bool usesStrength = false;
    for (size_t m = 0; m < mMaterials.size(); ++m) {
        const MaterialDef& md = mMaterials[m];
        json mat = {{"name", md.name},
                    {"pbrMetallicRoughness",
                     {{"baseColorFactor", {md.baseColor.x, md.baseColor.y, md.baseColor.z, 1.0}},
                      {"metallicFactor", md.metallic},
                      {"roughnessFactor", md.roughness}}}};
        const float peak = maxComponent(md.emission);
        if (peak > 0) {
            const float strength = std::max(peak, 1.f);
            const float3 f = md.emission / strength;
            mat["emissiveFactor"] = {f.x, f.y, f.z};
            if (strength > 1.f) {
                mat["extensions"]["KHR_materials_emissive_strength"]["emissiveStrength"] = strength;
                usesStrength = true;
            }
            mat["doubleSided"] = false;
        }
        materials.push_back(mat);

        const Part& p = mParts[m];
        if (p.indices.empty()) continue;
        Bounds3f b;
        for (float3 q : p.positions) b.expand(q);
        const size_t posOff = append(p.positions.data(), p.positions.size() * 12);
        const size_t nrmOff = append(p.normals.data(), p.normals.size() * 12);
        const size_t idxOff = append(p.indices.data(), p.indices.size() * 4);
        const int v0 = int(views.size());
        views.push_back({{"buffer", 0}, {"byteOffset", posOff}, {"byteLength", p.positions.size() * 12}, {"target", 34962}});
        views.push_back({{"buffer", 0}, {"byteOffset", nrmOff}, {"byteLength", p.normals.size() * 12}, {"target", 34962}});
        views.push_back({{"buffer", 0}, {"byteOffset", idxOff}, {"byteLength", p.indices.size() * 4}, {"target", 34963}});
        const int a0 = int(accessors.size());
        accessors.push_back({{"bufferView", v0}, {"componentType", 5126}, {"count", p.positions.size()}, {"type", "VEC3"},
                             {"min", {b.pMin.x, b.pMin.y, b.pMin.z}}, {"max", {b.pMax.x, b.pMax.y, b.pMax.z}}});
        accessors.push_back({{"bufferView", v0 + 1}, {"componentType", 5126}, {"count", p.normals.size()}, {"type", "VEC3"}});
        accessors.push_back({{"bufferView", v0 + 2}, {"componentType", 5125}, {"count", p.indices.size()}, {"type", "SCALAR"}});
        meshes.push_back({{"name", md.name},
                          {"primitives", {{{"attributes", {{"POSITION", a0}, {"NORMAL", a0 + 1}}}, {"indices", a0 + 2},
                                           {"material", int(m)}}}}});
        children.push_back(int(meshes.size()));  // node index: the root is node 0
    }
    json nodes = json::array();
    nodes.push_back({{"name", "root"},
                     {"translation", {rootTranslation.x, rootTranslation.y, rootTranslation.z}},
                     {"children", children}});
    for (size_t i = 0; i < meshes.size(); ++i) nodes.push_back({{"name", meshes[i]["name"]}, {"mesh", int(i)}});
    j["scene"] = 0;
    j["scenes"] = {{{"nodes", {0}}}};
    j["nodes"] = nodes;
    j["materials"] = materials;
    j["meshes"] = meshes;
    j["accessors"] = accessors;
    j["bufferViews"] = views;
    json buffer = {{"byteLength", bin.size()}};
    if (!bufferUri.empty()) buffer["uri"] = bufferUri;
    j["buffers"] = {buffer};
    if (usesStrength) j["extensionsUsed"] = {"KHR_materials_emissive_strength"};
    return j.dump();
}

void GltfWriter::writeGltf(const std::filesystem::path& path) const {
    std::filesystem::path binPath = path;
    binPath.replace_extension(".bin");
    std::vector<uint8_t> bin;
    const std::string text = buildJson(binPath.filename().string(), bin);
    writeBinaryFileAtomic(binPath, bin.data(), bin.size());
    writeTextFile(path, text);
}

void GltfWriter::writeGlb(const std::filesystem::path& path) const {
    std::vector<uint8_t> bin;
    std::string text = buildJson("", bin);
    while (text.size() % 4) text.push_back(' ');
    // GLB: 12-byte header, a JSON chunk, a BIN chunk (each 8-byte chunk header + 4-byte aligned data).
    std::vector<uint8_t> out;
    auto u32 = [&](uint32_t v) { out.insert(out.end(), reinterpret_cast<uint8_t*>(&v), reinterpret_cast<uint8_t*>(&v) + 4); };
    const uint32_t total = 12 + 8 + uint32_t(text.size()) + 8 + uint32_t(bin.size());
    u32(0x46546C67), u32(2), u32(total);
    u32(uint32_t(text.size())), u32(0x4E4F534A);
    out.insert(out.end(), text.begin(), text.end());
    u32(uint32_t(bin.size())), u32(0x004E4942);
    out.insert(out.end(), bin.begin(), bin.end());
    writeBinaryFileAtomic(path, out.data(), out.size());
}

}  // namespace ghost::gen
