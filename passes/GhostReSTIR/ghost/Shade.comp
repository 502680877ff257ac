#version 460
// GhostReSTIR-Shade kernel: the pixel estimate F(Y) * W of each reservoir (Ghost ReSTIR needs no re-tracing with
// another transmittance), and debug images of the reservoir: M, W, the sample's path length and whether the last
// reuse failed to shift a sample here (each in rgb). A non-finite estimate is dropped and counted. Where the Spatial
// pass computed the expected value of its choice (gEstimate, alpha 1: the same luminance, less colour noise), that is
// the colour instead.
#include "restir/GhostReservoir.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, std430) readonly buffer Reservoirs { GhostReservoir r[]; } gReservoirs;
layout(set = 0, binding = 1, rgba32f) uniform writeonly image2D gColor;
layout(set = 0, binding = 2, rgba32f) uniform writeonly image2D gDebugM;
layout(set = 0, binding = 3, rgba32f) uniform writeonly image2D gDebugW;
layout(set = 0, binding = 4, rgba32f) uniform writeonly image2D gDebugPathLength;
layout(set = 0, binding = 5, rgba32f) uniform writeonly image2D gDebugShiftFailed;
layout(set = 0, binding = 7, rgba32f) uniform writeonly image2D gDebugReconnection;
layout(set = 0, binding = 6, std430) buffer Stats { uint counters[2]; } gStats;  // [0] non-finite, [1] F/pHat mismatches
layout(set = 0, binding = 8) uniform sampler2D gEstimate;
layout(push_constant) uniform Push { uvec2 size; uint hasEstimate; } pc;

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (any(greaterThanEqual(p, pc.size))) return;
    GhostReservoir r = gReservoirs.r[p.y * pc.size.x + p.x];
    vec3 L = reservoirEstimate(r);  // F * W, or its expectation where the reuse passes kept one
    if (pc.hasEstimate != 0u) {
        vec4 e = texelFetch(gEstimate, ivec2(p), 0);
        if (e.w > 0.0) L = e.xyz;
    }
    if (!isFiniteVec(L)) {
        L = vec3(0.0);
        atomicAdd(gStats.counters[0], 1u);
    }
    // The stored target must be luminance(F) of the stored F (every stage evaluates the same function).
    if (reservoirValid(r) && abs(ghostTargetPdf(r.F) - r.pHat) > 1e-5 * max(r.pHat, 1e-20)) atomicAdd(gStats.counters[1], 1u);
    ivec2 q = ivec2(p);
    imageStore(gColor, q, vec4(L, 1.0));
    imageStore(gDebugM, q, vec4(vec3(r.M), 1.0));
    imageStore(gDebugW, q, vec4(vec3(r.W), 1.0));
    imageStore(gDebugPathLength, q, vec4(vec3(float(reservoirPathLength(r))), 1.0));
    imageStore(gDebugReconnection, q, vec4(vec3(float(reservoirK(r))), 1.0));
    imageStore(gDebugShiftFailed, q, vec4(vec3((reservoirFlags(r) & kReservoirShiftFailed) != 0u ? 1.0 : 0.0), 1.0));
}
