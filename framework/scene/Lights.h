// Lights: every emitter of a scene in one list for the GPU: quad area lights, emissive triangles (from glTF
// materials), point and spot lights, and the environment. The list is sampled in proportion to power (a CDF),
// and pmf / solid-angle pdf evaluations make MIS possible. Units follow DESIGN.md: quads, triangles and the
// environment give radiance; point and spot lights give intensity.
//
// GPU layout (std430): PackedLight lights[] (80 bytes each); float cdf[count + 1] (cdf[0] = 0, cdf[count] = 1);
// uint triangleLight[triangles] (light index of an emissive mesh triangle, or 0xffffffff).
#pragma once

#include <vector>

#include "scene/Math.h"
#include "scene/Mesh.h"
#include "scene/SceneFile.h"

namespace ghost {

enum class PackedLightType : uint32_t { Quad = 0, Triangle = 1, Point = 2, Spot = 3, Environment = 4 };
constexpr uint32_t kLightTwoSided = 1;

struct PackedLight {
    float3 position;       // quad: a corner; triangle: v0; point/spot: the position
    uint32_t type = 0;     // PackedLightType
    float3 e1;             // quad/triangle: first edge; spot: unit direction
    float area = 0;        // quad/triangle: area
    float3 e2;             // quad/triangle: second edge (quad normal: normalize(cross(e1, e2)))
    uint32_t flags = 0;    // kLightTwoSided
    float3 emission;       // radiance (quad, triangle, environment: average radiance) or intensity (point, spot)
    float power = 0;       // luminance power used by the CDF
    float cosFalloffStart = 1, cosFalloffEnd = 0;  // spot
    uint32_t triangle = ~0u;                       // triangle: its mesh triangle index
    float pad = 0;
};
static_assert(sizeof(PackedLight) == 80, "std430 layout");

struct LightSample {
    float3 p;          // point on the light (for the environment, ref + wi)
    float3 n;          // light normal at p (zero for point/spot/environment)
    float3 wi;         // unit direction from the reference point to p
    float distance = 0;
    float3 L;          // radiance arriving along -wi (point/spot: intensity / distance^2)
    float pdf = 0;     // solid-angle density of wi given this light (1 for delta lights)
    bool delta = false;
};

// Samples a point on one light as seen from `ref` (area lights uniformly by area). Not for the environment.
LightSample sampleLight(const PackedLight& light, float3 ref, float2 u);
// Solid-angle pdf of sampleLight returning the point `p` (normal `n`) from `ref`; 0 for delta lights.
float lightPdf(const PackedLight& light, float3 ref, float3 p, float3 n);
// Radiance leaving an area light at a point with normal `n` toward direction `w` (0 on the back of a one-sided light).
float3 areaLightRadiance(const PackedLight& light, float3 n, float3 w);
// pbrt-v4 power of one light (luminance of emission times the area/solid-angle factor).
float lightPower(const PackedLight& light);

class LightList {
public:
    // Lights from the scene file and the mesh's emissive triangles; `environmentPower` > 0 adds the environment
    // as the last entry with `environmentRadiance` as its average radiance.
    static LightList build(const std::vector<LightDesc>& lights, const TriangleMesh& mesh, float environmentPower = 0.f,
                           float3 environmentRadiance = {});

    const std::vector<PackedLight>& lights() const { return mLights; }
    const std::vector<float>& cdf() const { return mCdf; }
    const std::vector<uint32_t>& triangleLight() const { return mTriangleLight; }
    size_t size() const { return mLights.size(); }
    float totalPower() const { return mTotalPower; }
    // Index of the environment entry, or ~0u.
    uint32_t environmentIndex() const { return mEnvironmentIndex; }

    // Picks a light in proportion to power; returns its index and probability. Needs a non-empty list.
    uint32_t sample(float u, float& pmf) const;
    float pmf(uint32_t index) const;

private:
    std::vector<PackedLight> mLights;
    std::vector<float> mCdf;
    std::vector<uint32_t> mTriangleLight;
    float mTotalPower = 0;
    uint32_t mEnvironmentIndex = ~0u;
};

}  // namespace ghost
