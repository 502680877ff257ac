// BVH: a bounding volume hierarchy over a TriangleMesh, built on the CPU with binned SAH into a flat node array
// for the GPU, plus the CPU traversal (closest hit, any hit) that the GPU traversal in shaders/ mirrors and that
// tests use as the reference.
//
// GPU layout (std430):
//   struct BVHNode { vec3 boundsMin; uint leftOrFirst; vec3 boundsMax; uint triCount; };  // 32 bytes
//     interior: triCount == 0, children at leftOrFirst and leftOrFirst + 1; root is node 0
//     leaf: triangles leftOrFirst .. leftOrFirst + triCount - 1 of the BVH triangle array
//   struct BVHTriangle { vec3 v0; uint triangle; vec3 e1; float pad0; vec3 e2; float pad1; };  // 48 bytes
//     in leaf order; `triangle` indexes the mesh's indices / materialIds (e1 = v1 - v0, e2 = v2 - v0)
#pragma once

#include <vector>

#include "scene/Math.h"
#include "scene/Mesh.h"

namespace ghost {

struct BVHNode {
    float3 boundsMin;
    uint32_t leftOrFirst = 0;
    float3 boundsMax;
    uint32_t triCount = 0;
    bool isLeaf() const { return triCount > 0; }
};
static_assert(sizeof(BVHNode) == 32, "std430 layout");

struct BVHTriangle {
    float3 v0;
    uint32_t triangle = 0;
    float3 e1;
    float pad0 = 0;
    float3 e2;
    float pad1 = 0;
};
static_assert(sizeof(BVHTriangle) == 48, "std430 layout");

struct Ray {
    float3 o, d;
    float tMin = 0.f, tMax = kInf;
};

struct TriangleHit {
    float t = kInf;
    uint32_t triangle = ~0u;  // mesh triangle index; ~0u = no hit
    float b1 = 0, b2 = 0;     // barycentrics of v1 and v2
    bool hit() const { return triangle != ~0u; }
};

struct BVHBuildOptions {
    uint32_t binCount = 16;
    uint32_t maxLeafSize = 8;    // leaves are split further when larger, even against SAH
    float traversalCost = 1.f;   // relative to one triangle test
};

// Moller-Trumbore; returns t in (tMin, tMax) or kInf, with barycentrics.
float intersectTriangle(const Ray& ray, float3 v0, float3 e1, float3 e2, float& b1, float& b2);

// Moves a ray origin on a surface off it along the geometric normal by a few ulps (Waechter & Binder 2019), so
// the next ray does not hit the surface it leaves; mirrored in GLSL.
float3 offsetRayOrigin(float3 p, float3 n);

class BVH {
public:
    static BVH build(const TriangleMesh& mesh, const BVHBuildOptions& options = {});

    const std::vector<BVHNode>& nodes() const { return mNodes; }
    const std::vector<BVHTriangle>& triangles() const { return mTriangles; }
    Bounds3f bounds() const;
    uint32_t depth() const { return mDepth; }

    TriangleHit closestHit(const Ray& ray) const;
    bool anyHit(const Ray& ray) const;

private:
    std::vector<BVHNode> mNodes;
    std::vector<BVHTriangle> mTriangles;
    uint32_t mDepth = 0;
};

// Reference: tests every triangle.
TriangleHit closestHitBruteForce(const TriangleMesh& mesh, const Ray& ray);

}  // namespace ghost
