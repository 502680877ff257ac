#version 460
// ApproxRays: per ray through volume pc.volume, the three transmittances of shaders/volume/ApproxTransmittance.glsl:
// T* (regular tracking, nearest, on pc.starLevel of pc.starCopy), T~ (ray marching on pc.tildeLevel of
// pc.tildeCopy at pc.stepVoxels) and T (the exact trilinear transmittance on pc.exactLevel of pc.exactCopy), and
// the number of walks that stopped before the ray's end.
#include "volume/ApproxTransmittance.glsl"

layout(local_size_x = 64) in;
struct RayIn { vec4 o; vec4 d; };  // o.w = tMin, d.w = tMax
layout(set = 0, binding = 0, std430) readonly buffer Rays { RayIn rays[]; } gRays;
layout(set = 0, binding = 1, std430) writeonly buffer Out { vec4 values[]; } gOut;
layout(push_constant) uniform Push {
    uint count, volume, starLevel, starCopy;
    uint tildeLevel, tildeCopy, exactLevel, exactCopy;
    float stepVoxels;
} pc;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= pc.count) return;
    Ray r = makeRay(gRays.rays[i].o.xyz, gRays.rays[i].d.xyz, gRays.rays[i].o.w, gRays.rays[i].d.w);
    uint truncations = 0u, steps;
    float star = approxTStar(pc.volume, r, pc.starLevel, pc.starCopy, truncations);
    float tilde = approxTTilde(pc.volume, r, pc.tildeLevel, pc.tildeCopy, pc.stepVoxels, truncations);
    bool truncated;
    float exact = regularTransmittanceOf(regularSource(pc.volume, pc.exactLevel, pc.exactCopy, true), r, steps, truncated);
    truncations += truncated ? 1u : 0u;
    gOut.values[i] = vec4(star, tilde, exact, float(truncations));
}
