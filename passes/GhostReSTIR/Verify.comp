#version 460
// GhostReSTIR-Shade's check (property verifyTarget): replays each pixel's sample in the pixel's own domain and
// compares the target with the stored one (ALGORITHMS.md section 6, consistency: p_hat stored by the pass that
// wrote the reservoir equals p_hat recomputed at shading). Counts the reservoirs checked and those that differ by
// more than 1e-3 relative.
#include "restir/GhostShift.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, std430) readonly buffer Reservoirs { GhostReservoir r[]; } gReservoirs;
layout(set = 0, binding = 1, std430) buffer Checks { uint counters[2]; } gChecks;  // [0] checked, [1] mismatches
layout(push_constant) uniform Push { uvec2 size; } pc;

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (any(greaterThanEqual(p, pc.size))) return;
    GhostReservoir r = gReservoirs.r[p.y * pc.size.x + p.x];
    if (!reservoirValid(r)) return;
    PathCounters counters = PathCounters(0u, 0u);
    vec3 x;
    vec3 F = ghostReplay(r, p, pc.size, false, counters, x);
    atomicAdd(gChecks.counters[0], 1u);
    float pHat = ghostTargetPdf(F);
    if (abs(pHat - r.pHat) > 1e-3 * max(r.pHat, 1e-20)) atomicAdd(gChecks.counters[1], 1u);
}
