// ShiftOutcome: how a Ghost ReSTIR shift ended and how the reuse passes count it (restir/GhostShift.glsl makes the
// shifts; ghost/SpatialReuse.glsl, which traces nothing, counts shifts made in an earlier dispatch). No path code, so
// a kernel without the path sampler can include it.
#ifndef GHOST_RESTIR_SHIFT_OUTCOME_GLSL
#define GHOST_RESTIR_SHIFT_OUTCOME_GLSL

#include "limits.glsl"
#include "restir/GhostReservoir.glsl"

// How a shift ended (ShiftResult.outcome; the reuse passes count them per pass, metrics shift.<name>).
const uint kShiftSuccess = 0u;      // the offset path has the event, with a finite non-zero Jacobian
const uint kShiftEndedEarly = 1u;   // the offset path ended before the event's segment
const uint kShiftOtherEvent = 2u;   // it reached the event's segment but has no such event there
const uint kShiftRuleChanged = 3u;  // the reconnection rule picks another vertex on the offset path
const uint kShiftBlocked = 4u;      // a surface or a light between x'_{k-1} and x_k
const uint kShiftNotScatter = 5u;   // x_k is no longer a scatter (the density changed there)
const uint kShiftBadJacobian = 6u;  // zero or non-finite Jacobian (or no direction toward x_k)
const uint kShiftNoNeighbour = 7u;  // the pass's: neighbour off the image or on a background pixel
const uint kShiftOutcomeCount = 8u;
// Successful shifts by how far the shifted target moved: |log2(p_offset |J| / p_base)| in
// [0, 1/16), [1/16, 1/4), [1/4, 1), [1, 2), [2, 4), [4, inf); separately for samples shifted by replay alone and for
// mapped ones (a reconnection, or a camera segment that keeps its end: reservoirHasJacobian).
const uint kShiftRatioBins = 6u;
const uint kShiftStatsWords = kShiftOutcomeCount + 2u * kShiftRatioBins;
uint shiftRatioBin(float pBase, float pOffsetJ) {
    float r = abs(log2(pOffsetJ / pBase));
    return r < 0.0625 ? 0u : r < 0.25 ? 1u : r < 1.0 ? 2u : r < 2.0 ? 3u : r < 4.0 ? 4u : 5u;
}
// Counts one shift at words [first, first + kShiftStatsWords) of a pass's counters.
#define GHOST_COUNT_SHIFT(counters, first, outcome, mapped, pBase, pOffsetJ)                                  \
    {                                                                                                       \
        atomicAdd(counters[(first) + (outcome)], 1u);                                                       \
        if ((outcome) == kShiftSuccess && (pBase) > 0.0)                                                    \
            atomicAdd(counters[(first) + kShiftOutcomeCount + ((mapped) ? kShiftRatioBins : 0u)     +       \
                               shiftRatioBin(pBase, pOffsetJ)], 1u);                                        \
    }

// Counts a dispatch's shift and the segments it traced at words [first, first + kShiftCostWords) of a pass's
// counters: the shifts, a 64-bit sum of segments, and with the device define GHOST_LANE_STATS (benchmarks:
// ghost-bench-restir --lanes) the lane work and group work of the shift (64 bits each; work = the replay's tentative
// collisions + segments, group work = the subgroup size times its busiest active lane's), whose ratio is the
// SIMD lane occupancy of the replays (lanes that returned early, off the image or with nothing to shift, are not in
// it).
const uint kShiftCostWords = 7u;
// The counters of the two reuse passes (ghost/Temporal.comp, ghost/Spatial.comp; passes/GhostReSTIR/ghost/GhostStage.h
// kReuse*): the pass's own words before kReuseForwardShifts (the last of them, 6 + kCutCount: Spatial's pairing
// mismatches, ghost/SpatialReuse.glsl), then the outcomes of the samples shifted here, of the
// inverse shifts, the cost.
const uint kReuseForwardShifts = 7u + kCutCount, kReuseInverseShifts = kReuseForwardShifts + kShiftStatsWords;
const uint kReuseCost = kReuseInverseShifts + kShiftStatsWords, kReuseStatsWords = kReuseCost + kShiftCostWords;

// A shifted sample: F in the offset domain (0 when the shift failed), where its event is, the offset's side of
// the Jacobian and the Jacobian itself (1 for random replay), and the reconnection segment as the offset drew it.
struct ShiftResult {
    vec3 F;
    vec3 x;
    float jacobian;   // log of the offset domain's side (stored when the sample moves there)
    float J;          // |du'/du| of this shift
    uint nulls;       // forced nulls on the offset's reconnection segment
    float tauToEnd, tauPastEnd;
    uint outcome;     // kShift*
    vec3 suffix;      // the sample's suffix in the offset domain (retraced: the offset path's; cached: the stored one)
};

// No shift (F = 0, J = 0).
ShiftResult noShift() {
    ShiftResult s;
    s.F = vec3(0.0), s.x = vec3(0.0), s.jacobian = 0.0, s.J = 0.0, s.nulls = 0u, s.tauToEnd = 0.0, s.tauPastEnd = 0.0;
    s.outcome = kShiftOtherEvent, s.suffix = vec3(0.0);
    return s;
}

// The sample as it is in the domain it was shifted to.
GhostReservoir shiftedReservoir(GhostReservoir r, ShiftResult s) {
    r.F = s.F, r.x = s.x, r.jacobian = s.jacobian, r.suffix = s.suffix;
    setReservoirFlag(r, kReservoirShifted, true);
    setReservoirColour(r, vec3(0.0), false);  // the expected estimate was the other domain's
    return r;
}

#endif
