// Mesh: triangle geometry and materials from glTF 2.0 (.gltf or .glb) through tinygltf, flattened to world space
// (node transforms, then the scene transform). Indexed triangles; materials read baseColorFactor,
// metallicFactor, roughnessFactor and emissiveFactor x KHR_materials_emissive_strength (textures are ignored).
// A required extension the loader does not support, a missing buffer, or an accessor out of range is an error
// naming the file.
//
// GPU layout (std430): Vertex[] (32 bytes), uint indices[3 * triangles], uint materialIds[triangles],
// Material[] (32 bytes). Emissive materials make their triangles area lights (Lights.h).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "scene/Math.h"

namespace ghost {

struct Vertex {
    float3 position;  // world space
    float u = 0;
    float3 normal;    // world space, unit length (face normal when the file has none)
    float v = 0;
};
static_assert(sizeof(Vertex) == 32, "std430 layout");

struct Material {
    float3 baseColor{0.8f, 0.8f, 0.8f};
    float metallic = 0.f;
    float3 emission{0, 0, 0};  // radiance: emissiveFactor * emissive_strength
    float roughness = 1.f;
    bool emissive() const { return maxComponent(emission) > 0.f; }
};
static_assert(sizeof(Material) == 32, "std430 layout");

struct TriangleMesh {
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices;      // 3 per triangle
    std::vector<uint32_t> materialIds;  // 1 per triangle
    std::vector<Material> materials;
    std::vector<uint8_t> materialDoubleSided;  // 1 per material: glTF doubleSided (two-sided emitters)

    size_t triangleCount() const { return materialIds.size(); }
    float3 position(size_t tri, int corner) const { return vertices[indices[3 * tri + corner]].position; }
    Bounds3f bounds() const;
    // Appends another mesh (its indices and material ids are offset).
    void append(const TriangleMesh& other);
};

// glTF extensions the loader accepts when a file lists them as required.
const std::vector<std::string>& supportedGltfExtensions();

TriangleMesh loadGltf(const std::filesystem::path& path, const float4x4& transform = float4x4::identity(),
                      const std::string& context = "");

}  // namespace ghost
