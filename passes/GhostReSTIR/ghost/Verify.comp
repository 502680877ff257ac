#version 460
// GhostReSTIR-Shade's check (property verifyTarget; docs/algorithms.md section 6). For each pixel's sample:
// - consistency: the shift of the sample into its own domain (the identity) reproduces the stored target and, for
//   a mapped sample (a reconnection or a camera segment that keeps its end), the stored side of the Jacobian (both
//   to 1e-3 relative);
// - inverse reparameterization: for a sample still in the domain it was drawn in, that identity shift must find
//   the base segment again: n forced nulls, the crossing depth split into the stream's tau_n (up to x_k) and
//   tau_{n+1} (past it) to 1e-3 relative or 1e-4 absolute;
// - invertibility and reciprocity (mapped samples): the sample shifted to a pixel pc.offset away and back must succeed both ways,
//   come back with the same target, and J(u) J(T(u)) = 1 (the largest |J J' - 1| is recorded);
// - the cached suffix (samples that have one): the shift to that pixel traced again past x_k succeeds exactly when
//   the shift that stops at x_k does, with the same target and Jacobian to 1e-3 relative (the largest relative
//   target difference is recorded).
// The host dispatches the four shifts one per dispatch (pc.phase).
#include "restir/GhostShift.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, std430) readonly buffer Reservoirs { GhostReservoir r[]; } gReservoirs;
// [0] checked, [1] target mismatches, [2] reconnecting samples, [3] Jacobian-side mismatches (mapped samples), [4] reconnecting
// samples in their own domain, [5] of them with a different segment, [6] round trips tried (reconnecting samples
// whose forward shift succeeded; every mapped sample under cameraShift: copy), [7] of them with n' != n, [8] round trips that failed back or came back with
// another target, [9] max |J J' - 1| (float bits), [10] forward shifts of reconnecting samples tried,
// [11 + b] shifts cut by limits.glsl reason b, then [kSuffix] suffix checks, [kSuffix + 1] of them that differ, and
// [kSuffix + 2] the largest relative target difference between the two (float bits).
const uint kSuffix = 11u + kCutCount;
layout(set = 0, binding = 1, std430) buffer Checks { uint counters[kSuffix + 3u]; } gChecks;
layout(set = 0, binding = 2, std430) buffer State { vec4 s[]; } gState;  // two per pixel (see main)
layout(push_constant) uniform Push {
    uvec2 size;
    ivec2 offset;  // the round trip's other pixel (wrapped into the image)
    uint phase;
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
    bool mapped = reservoirHasJacobian(r);  // a reconnection or a camera segment that keeps its end
    uvec2 b = uvec2((ivec2(p) + pc.offset + ivec2(pc.size)) % ivec2(pc.size));
    PathCounters counters = pathCountersInit();

    // One shift per dispatch (pc.phase; a loop around several would itself be a top-level loop the driver's limit
    // cuts, limits.glsl): 0 the identity, 1 to pixel b, 2 back from b (reconnecting samples whose shift worked),
    // 3 to pixel b again, traced past x_k (samples with a cached suffix).
    // gState keeps (target, nulls, J) of the identity and (J, nulls, log side, target) of the shift to b.
    if (pc.phase > 0u && !mapped) return;
    if (pc.phase == 3u && !reservoirHasSuffix(r)) return;
    uint index = p.y * pc.size.x + p.x;
    // The one call of the path code (each call site inlines a whole path: keep it to one).
    GhostReservoir base = r;
    vec4 one = pc.phase >= 2u ? gState.s[2u * index + 1u] : vec4(0.0);
    if (pc.phase == 2u) {
        if (!(one.x > 0.0)) return;
        base.jacobian = one.z;  // the sample as it is at b
    }
    ShiftResult sh = ghostShift(base, pc.phase == 1u || pc.phase == 3u ? b : p, pc.size, false, pc.phase == 3u, counters);
    if (pc.phase == 0u) {
        gState.s[2u * index] = vec4(ghostTargetPdf(sh.F), uintBitsToFloat(sh.nulls), sh.J, 0.0);
        atomicAdd(gChecks.counters[0], 1u);
        if (relativeDiffers(ghostTargetPdf(sh.F), r.pHat)) atomicAdd(gChecks.counters[1], 1u);
        if (mapped) {
            if (reconnects) atomicAdd(gChecks.counters[2], 1u);
            // The stored side is a logarithm: 1e-3 relative on the side is 1e-3 absolute on its log.
            if (!(sh.J > 0.0) || abs(sh.jacobian - r.jacobian) > 1e-3) atomicAdd(gChecks.counters[3], 1u);
            if (reconnects && (reservoirFlags(r) & kReservoirShifted) == 0u) {
                atomicAdd(gChecks.counters[4], 1u);
                uint n = reservoirBaseNulls(r);
                Rng path;
                path.key = r.pathKey, path.counter = 0u;
                DepthSequence stored = depthSequence(segmentStream(path, reservoirK(r) - 1u), kNoMerge, 0.0);
                bool surface = (reservoirFlags(r) & kReservoirSurfaceXk) != 0u;
                bool differs = sh.nulls != n;
                if (!surface) {
                    differs = differs || depthDiffers(sh.tauToEnd, depthSequenceAt(stored, n)) ||
                              depthDiffers(sh.tauPastEnd, depthSequenceAt(stored, n + 1u));
                }
                if (differs) atomicAdd(gChecks.counters[5], 1u);
            }
        }
    } else if (pc.phase == 1u) {
        gState.s[2u * index + 1u] = vec4(sh.J, uintBitsToFloat(sh.nulls), sh.jacobian, ghostTargetPdf(sh.F));
        atomicAdd(gChecks.counters[10], 1u);
        if (sh.J > 0.0) {
            atomicAdd(gChecks.counters[6], 1u);
            if (sh.nulls != floatBitsToUint(gState.s[2u * index].y)) atomicAdd(gChecks.counters[7], 1u);
        }
    } else if (pc.phase == 3u) {
        atomicAdd(gChecks.counters[kSuffix], 1u);
        float target = ghostTargetPdf(sh.F);
        bool bothOk = sh.J > 0.0 && one.x > 0.0;
        if ((sh.J > 0.0) != (one.x > 0.0) || (bothOk && (relativeDiffers(target, one.w) || relativeDiffers(sh.J, one.x))))
            atomicAdd(gChecks.counters[kSuffix + 1u], 1u);
        if (bothOk) atomicMax(gChecks.counters[kSuffix + 2u], floatBitsToUint(abs(target - one.w) / max(one.w, 1e-20)));
    } else {
        vec4 zero = gState.s[2u * index];
        if (!(sh.J > 0.0) || relativeDiffers(ghostTargetPdf(sh.F), zero.x)) {
            atomicAdd(gChecks.counters[8], 1u);
        } else {
            atomicMax(gChecks.counters[9], floatBitsToUint(abs(one.x * sh.J - 1.0)));
        }
    }
    GHOST_COUNT_CUTS(gChecks.counters, 11u);
}
