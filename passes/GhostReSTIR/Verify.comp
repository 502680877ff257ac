#version 460
// GhostReSTIR-Shade's check (property verifyTarget; ALGORITHMS.md section 6). For each pixel's sample:
// - consistency: the shift of the sample into its own domain (the identity) reproduces the stored target and, for
//   a reconnecting sample, the stored side of the Jacobian (both to 1e-3 relative);
// - inverse reparameterization: for a sample still in the domain it was drawn in, that identity shift must find
//   the base segment again: n forced nulls, the crossing depth split into the stream's tau_n (up to x_k) and
//   tau_{n+1} (past it) to 1e-3 relative or 1e-4 absolute;
// - invertibility and reciprocity: the sample shifted to a pixel pc.offset away and back must succeed both ways,
//   come back with the same target, and J(u) J(T(u)) = 1 (the largest |J J' - 1| is recorded).
// The three shifts run in one [[dont_unroll]] loop (one copy of the path code).
#include "restir/GhostShift.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, std430) readonly buffer Reservoirs { GhostReservoir r[]; } gReservoirs;
// [0] checked, [1] target mismatches, [2] reconnecting samples, [3] Jacobian-side mismatches, [4] reconnecting
// samples in their own domain, [5] of them with a different segment, [6] round trips tried (reconnecting samples
// whose forward shift succeeded), [7] of them with n' != n, [8] round trips that failed back or came back with
// another target, [9] max |J J' - 1| (float bits), [10] forward shifts of reconnecting samples tried,
// [11 + b] shifts cut by limits.glsl reason b.
layout(set = 0, binding = 1, std430) buffer Checks { uint counters[11 + kCutCount]; } gChecks;
layout(push_constant) uniform Push {
    uvec2 size;
    ivec2 offset;  // the round trip's other pixel (wrapped into the image)
} pc;

bool relativeDiffers(float a, float b) { return abs(a - b) > 1e-3 * max(abs(b), 1e-20); }
// Optical depths: 1e-3 relative or 1e-4 absolute (a real collision just past a null has a tiny tau_n).
bool depthDiffers(float a, float b) { return abs(a - b) > 1e-4 + 1e-3 * abs(b); }

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (any(greaterThanEqual(p, pc.size))) return;
    GhostReservoir r = gReservoirs.r[p.y * pc.size.x + p.x];
    if (!reservoirValid(r)) return;
    bool reconnects = reservoirK(r) != 0u;
    uvec2 b = uvec2((ivec2(p) + pc.offset + ivec2(pc.size)) % ivec2(pc.size));
    PathCounters counters = PathCounters(0u, 0u);

    // Shifts: 0 the identity, 1 to pixel b, 2 back from b (only for a reconnecting sample whose shift to b worked).
    ShiftResult s0, s1, s2;
    s0.J = 0.0, s1.J = 0.0, s2.J = 0.0;
    GhostReservoir there = r;
    uint jobs = reconnects ? 3u : 1u;
    [[dont_unroll]] for (uint job = 0u; job < jobs; ++job) {
        if (job == 2u && !(s1.J > 0.0)) break;
        ShiftResult s = ghostShift(job == 2u ? there : r, job == 1u ? b : p, pc.size, false, counters);
        if (job == 0u) s0 = s;
        else if (job == 1u) s1 = s, there = shiftedReservoir(r, s);
        else s2 = s;
    }

    atomicAdd(gChecks.counters[0], 1u);
    if (relativeDiffers(ghostTargetPdf(s0.F), r.pHat)) atomicAdd(gChecks.counters[1], 1u);
    if (reconnects) {
        atomicAdd(gChecks.counters[2], 1u);
        if (!(s0.J > 0.0) || relativeDiffers(s0.jacobian, r.jacobian)) atomicAdd(gChecks.counters[3], 1u);
        if ((reservoirFlags(r) & kReservoirShifted) == 0u) {
            atomicAdd(gChecks.counters[4], 1u);
            uint n = reservoirBaseNulls(r);
            Rng path;
            path.key = r.pathKey, path.counter = 0u;
            DepthSequence stored = depthSequence(segmentStream(path, reservoirK(r) - 1u), kNoMerge, 0.0);
            bool surface = (reservoirFlags(r) & kReservoirSurfaceXk) != 0u;
            bool differs = s0.nulls != n;
            if (!surface) {
                differs = differs || depthDiffers(s0.tauToEnd, depthSequenceAt(stored, n)) ||
                          depthDiffers(s0.tauPastEnd, depthSequenceAt(stored, n + 1u));
            }
            if (differs) atomicAdd(gChecks.counters[5], 1u);
        }
        atomicAdd(gChecks.counters[10], 1u);
        if (s1.J > 0.0) {
            atomicAdd(gChecks.counters[6], 1u);
            if (s1.nulls != s0.nulls) atomicAdd(gChecks.counters[7], 1u);
            if (!(s2.J > 0.0) || relativeDiffers(ghostTargetPdf(s2.F), ghostTargetPdf(s0.F))) {
                atomicAdd(gChecks.counters[8], 1u);
            } else {
                atomicMax(gChecks.counters[9], floatBitsToUint(abs(s1.J * s2.J - 1.0)));
            }
        }
    }
    GHOST_COUNT_CUTS(gChecks.counters, 11u);
}
