// GltfWriter: builds small glTF 2.0 scenes of boxes and quads (one mesh per material, all under one root node
// with a translation) and writes them as .gltf + .bin or as .glb. Emission above 1 uses
// KHR_materials_emissive_strength, as exporters do.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "scene/Math.h"

namespace ghost::gen {

class GltfWriter {
public:
    int addMaterial(const std::string& name, float3 baseColor, float roughness, float metallic = 0.f,
                    float3 emission = {0, 0, 0});
    // Axis-aligned box with outward faces.
    void addBox(float3 lo, float3 hi, int material);
    // Parallelogram centred at `center` with edges u, v, facing normalize(cross(u, v)).
    void addQuad(float3 center, float3 u, float3 v, int material);
    // Geometry is stored relative to the root node, whose translation is `rootTranslation`.
    float3 rootTranslation{0, 0, 0};

    void writeGltf(const std::filesystem::path& path) const;  // and path with extension .bin
    void writeGlb(const std::filesystem::path& path) const;

private:
    struct Part {
        std::vector<float3> positions, normals;
        std::vector<uint32_t> indices;
    };
    struct MaterialDef {
        std::string name;
        float3 baseColor, emission;
        float roughness, metallic;
    };
    std::string buildJson(const std::string& bufferUri, std::vector<uint8_t>& bin) const;

    std::vector<MaterialDef> mMaterials;
    std::vector<Part> mParts;  // one per material
};

}  // namespace ghost::gen
