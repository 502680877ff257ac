// bvh: closest-hit and any-hit traversal of the scene's BVH (framework/scene/BVH.h), mirroring BVH::closestHit and
// BVH::anyHit on the CPU: Moller-Trumbore triangles, NaN-safe slab tests, a 64-entry stack, nearer child first.
// Hits count for t in (ray.tMin, ray.tMax); leave surfaces from offsetRayOrigin (ray.glsl) for robustness.
// GHOST_SCENE_NO_TRIANGLES (a kernel built for a scene without triangles, SceneGpu.h sceneKernelDefines): both
// traversals are `return false`, so the compiler drops them and every surface branch after them.
#ifndef GHOST_BVH_GLSL
#define GHOST_BVH_GLSL

#include "limits.glsl"
#include "ray.glsl"
#include "scene/SceneBindings.glsl"

struct TriangleHit {
    float t;
    uint triangle;   // mesh triangle index, 0xffffffff = no hit
    float b1, b2;    // barycentrics of v1 and v2
};

// Returns t in (tMin, tMax) or +inf, with barycentrics.
float intersectTriangle(Ray ray, vec3 v0, vec3 e1, vec3 e2, out float b1, out float b2) {
    b1 = 0.0, b2 = 0.0;
    vec3 pvec = cross(ray.d, e2);
    float det = dot(e1, pvec);
    if (det == 0.0) return 1.0 / 0.0;
    float invDet = 1.0 / det;
    vec3 tvec = ray.o - v0;
    float u = dot(tvec, pvec) * invDet;
    if (u < 0.0 || u > 1.0) return 1.0 / 0.0;
    vec3 qvec = cross(tvec, e1);
    float v = dot(ray.d, qvec) * invDet;
    if (v < 0.0 || u + v > 1.0) return 1.0 / 0.0;
    float t = dot(e2, qvec) * invDet;
    if (!(t > ray.tMin && t < ray.tMax)) return 1.0 / 0.0;
    b1 = u, b2 = v;
    return t;
}

// Slab test against [tMin, tMax]; returns the entry distance or +inf (0 * inf NaNs keep the previous bound).
float intersectBounds(vec3 bmin, vec3 bmax, Ray ray, vec3 invD) {
    float t0 = ray.tMin, t1 = ray.tMax;
    for (int a = 0; a < 3; ++a) {
        float tn = (bmin[a] - ray.o[a]) * invD[a], tf = (bmax[a] - ray.o[a]) * invD[a];
        if (tn > tf) { float s = tn; tn = tf; tf = s; }
        t0 = tn > t0 ? tn : t0;
        t1 = tf < t1 ? tf : t1;
        if (t0 > t1) return 1.0 / 0.0;
    }
    return t0;
}

bool bvhClosestHit(Ray ray, out TriangleHit hit) {
    hit.t = 1.0 / 0.0, hit.triangle = 0xffffffffu, hit.b1 = 0.0, hit.b2 = 0.0;
#ifdef GHOST_SCENE_NO_TRIANGLES
    return false;
#else
    if (gScene.triangleCount == 0u) return false;
    vec3 invD = 1.0 / ray.d;
    if (isinf(intersectBounds(gSceneBvhNodes.nodes[0].boundsMin, gSceneBvhNodes.nodes[0].boundsMax, ray, invD)))
        return false;
    uint stack[64];
    int sp = 0;
    stack[sp++] = 0u;
    while (sp > 0) {
        BVHNode node = gSceneBvhNodes.nodes[stack[--sp]];
        if (node.triCount > 0u) {
            for (uint i = node.leftOrFirst; i < node.leftOrFirst + node.triCount; ++i) {
                BVHTriangle tri = gSceneBvhTriangles.triangles[i];
                float b1, b2;
                float t = intersectTriangle(ray, tri.v0, tri.e1, tri.e2, b1, b2);
                if (t < ray.tMax) {
                    ray.tMax = t;
                    hit.t = t, hit.triangle = tri.triangle, hit.b1 = b1, hit.b2 = b2;
                }
            }
            continue;
        }
        // Visit the nearer child first (pushed last).
        uint a = node.leftOrFirst, c = node.leftOrFirst + 1u;
        float ta = intersectBounds(gSceneBvhNodes.nodes[a].boundsMin, gSceneBvhNodes.nodes[a].boundsMax, ray, invD);
        float tc = intersectBounds(gSceneBvhNodes.nodes[c].boundsMin, gSceneBvhNodes.nodes[c].boundsMax, ray, invD);
        if (ta > tc) {
            uint s = a; a = c; c = s;
            float st = ta; ta = tc; tc = st;
        }
        if (sp > 62) break;  // deeper than the CPU builder ever makes (it asserts the same bound)
        if (!isinf(tc)) stack[sp++] = c;
        if (!isinf(ta)) stack[sp++] = a;
    }
    // Nodes left on the stack: the driver ended the traversal (limits.glsl), and a nearer hit may be missing.
    if (sp > 0) noteCut(kCutLoop);
    return hit.triangle != 0xffffffffu;
#endif
}

// Visibility: true when anything lies on the ray in (tMin, tMax).
bool bvhAnyHit(Ray ray) {
#ifdef GHOST_SCENE_NO_TRIANGLES
    return false;
#else
    if (gScene.triangleCount == 0u) return false;
    vec3 invD = 1.0 / ray.d;
    uint stack[64];
    int sp = 0;
    stack[sp++] = 0u;
    while (sp > 0) {
        BVHNode node = gSceneBvhNodes.nodes[stack[--sp]];
        if (isinf(intersectBounds(node.boundsMin, node.boundsMax, ray, invD))) continue;
        if (node.triCount > 0u) {
            for (uint i = node.leftOrFirst; i < node.leftOrFirst + node.triCount; ++i) {
                BVHTriangle tri = gSceneBvhTriangles.triangles[i];
                float b1, b2;
                if (!isinf(intersectTriangle(ray, tri.v0, tri.e1, tri.e2, b1, b2))) return true;
            }
            continue;
        }
        if (sp > 62) break;
        stack[sp++] = node.leftOrFirst + 1u;
        stack[sp++] = node.leftOrFirst;
    }
    if (sp > 0) noteCut(kCutLoop);  // as in bvhClosestHit
    return false;
#endif
}

#endif
