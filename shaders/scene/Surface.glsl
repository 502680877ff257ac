// Surface: what a path needs at a BVH hit: position, geometric and shading normals, texture coordinates and the
// material, from the mesh buffers (framework/scene/Mesh.h).
#ifndef GHOST_SURFACE_GLSL
#define GHOST_SURFACE_GLSL

#include "bvh.glsl"

struct SurfaceHit {
    vec3 position;
    uint material;
    vec3 geometricNormal;  // unit, faces the incoming ray (dot(ng, ray.d) <= 0)
    float t;
    vec3 shadingNormal;    // unit, interpolated vertex normal flipped to the geometric normal's side
    uint triangle;
    vec2 uv;
};

SurfaceHit surfaceAt(Ray ray, TriangleHit hit) {
    SurfaceHit s;
    uint i0 = gSceneIndices.indices[3u * hit.triangle], i1 = gSceneIndices.indices[3u * hit.triangle + 1u],
         i2 = gSceneIndices.indices[3u * hit.triangle + 2u];
    Vertex v0 = gSceneVertices.vertices[i0], v1 = gSceneVertices.vertices[i1], v2 = gSceneVertices.vertices[i2];
    float b0 = 1.0 - hit.b1 - hit.b2;
    // Position from the barycentrics (on the triangle, unlike o + t d) keeps offsetRayOrigin's few ulps enough.
    s.position = b0 * v0.position + hit.b1 * v1.position + hit.b2 * v2.position;
    vec3 ng = normalize(cross(v1.position - v0.position, v2.position - v0.position));
    if (dot(ng, ray.d) > 0.0) ng = -ng;
    s.geometricNormal = ng;
    vec3 ns = b0 * v0.normal + hit.b1 * v1.normal + hit.b2 * v2.normal;
    ns = dot(ns, ns) > 0.0 ? normalize(ns) : ng;
    s.shadingNormal = dot(ns, ng) < 0.0 ? -ns : ns;
    s.uv = b0 * vec2(v0.u, v0.v) + hit.b1 * vec2(v1.u, v1.v) + hit.b2 * vec2(v2.u, v2.v);
    s.material = gSceneMaterialIds.ids[hit.triangle];
    s.t = hit.t;
    s.triangle = hit.triangle;
    return s;
}

Material sceneMaterial(uint id) { return gSceneMaterials.materials[id]; }

#endif
