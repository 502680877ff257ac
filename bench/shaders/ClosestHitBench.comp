#version 460
// ClosestHitBench: one primary ray per pixel through the scene camera (jittered per pass), closest hit through the
// scene BVH; writes t so nothing is optimized away.
#include "bvh.glsl"
#include "camera.glsl"
#include "rng.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, std430) writeonly buffer Out { float t[]; } gOut;
layout(push_constant) uniform Push { uvec2 size; uint pass; } pc;

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (any(greaterThanEqual(p, pc.size))) return;
    Rng rng = rngCreate(p, pc.pass, 0u, 0u, 0u);
    Ray ray = cameraRay(gScene.camera, (vec2(p) + rngNext2(rng)) * gScene.camera.resolution / vec2(pc.size));
    TriangleHit hit;
    bvhClosestHit(ray, hit);
    gOut.t[p.y * pc.size.x + p.x] = hit.t;
}
