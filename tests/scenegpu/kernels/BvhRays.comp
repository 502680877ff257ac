#version 460
// BvhRays: closest hit and any hit of each ray through the scene BVH, the surface at the hit, and the closest
// hit of the mirror ray leaving that surface from offsetRayOrigin (which must never be the same triangle).
#include "scene/Surface.glsl"

layout(local_size_x = 64) in;
struct RayIn { vec4 o; vec4 d; };  // o.w = tMin, d.w = tMax
layout(set = 0, binding = 0, std430) readonly buffer Rays { RayIn rays[]; } gRays;
layout(set = 0, binding = 1, std430) writeonly buffer Hits { vec4 hits[]; } gHits;  // 3 per ray
layout(push_constant) uniform Push { uint count; } pc;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= pc.count) return;
    Ray r = makeRay(gRays.rays[i].o.xyz, gRays.rays[i].d.xyz, gRays.rays[i].o.w, gRays.rays[i].d.w);
    TriangleHit h;
    bool hit = bvhClosestHit(r, h);
    gHits.hits[3u * i] = vec4(h.t, uintBitsToFloat(h.triangle), h.b1, h.b2);
    float material = -1.0, facing = 0.0;
    TriangleHit h2;
    h2.t = -1.0, h2.triangle = 0xffffffffu;
    if (hit) {
        SurfaceHit s = surfaceAt(r, h);
        material = float(s.material);
        facing = dot(s.geometricNormal, r.d);  // <= 0 always
        Ray bounce = makeRay(offsetRayOrigin(s.position, s.geometricNormal), reflect(r.d, s.geometricNormal), 0.0, 1.0 / 0.0);
        bvhClosestHit(bounce, h2);
    }
    gHits.hits[3u * i + 1u] = vec4(bvhAnyHit(r) ? 1.0 : 0.0, material, facing, hit ? 1.0 : 0.0);
    gHits.hits[3u * i + 2u] = vec4(h2.t, uintBitsToFloat(h2.triangle), 0.0, 0.0);
}
