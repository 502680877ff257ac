// TemporalCombine: the combination step of Ghost ReSTIR's temporal reuse, shared by the kernel that traces the
// shifts (ghost/Temporal.comp, which states the weights) and the one for frames where nothing moved
// (ghost/TemporalIdentity.comp, the identity shift: nothing traced).
#ifndef GHOST_TEMPORAL_COMBINE_GLSL
#define GHOST_TEMPORAL_COMBINE_GLSL

#include "restir/GhostReservoir.glsl"
#include "restir/ResamplingMis.glsl"
#include "pathStreams.glsl"

// This frame's reservoir c (confidence M_c = c.M) combined with the previous one, prev (confidence M_p =
// min(prev.M, maxHistory M_c)), whose sample as it is in this pixel's domain is `shifted`: the generalized balance
// heuristic over {current, previous} with pp_yc = p_p(y_c') J' (the current sample in the previous domain), pp_yp =
// p_p(y_p), pc_xp = p_c(x_p) |J| for the resampling weight and pc_xp_mis for the MIS weight (Temporal.comp), the
// choice drawn from the reuse stream of pixel p; the result flagged as shifted-and-failed and as background where
// they apply.
GhostReservoir temporalCombine(GhostReservoir c, GhostReservoir prev, GhostReservoir shifted, float maxHistory,
                               float pp_yc, float pp_yp, float pc_xp, float pc_xp_mis, uvec2 p, uint frame,
                               uint seed, bool background) {
    float M_c = c.M, M_p = min(prev.M, maxHistory * c.M);
    bool prevValid = reservoirValid(prev);
    Rng choice = rngSegment(pathStreamSalted(p, frame, 1u, seed, kSaltReSTIRReuse), 0u);
    float m_c = balanceWeight2(M_c, c.pHat, M_p, pp_yc);
    float m_p = prevValid && pp_yp > 0.0 ? balanceWeight2(M_p, pp_yp, M_c, pc_xp_mis) : 0.0;
    ReservoirStream s = ReservoirStream(0.0, 0.0);
    GhostReservoir out_ = c;
    streamCandidate(s, m_c * c.pHat * c.W, rngNext(choice));
    if (streamCandidate(s, m_p * pc_xp * prev.W, rngNext(choice))) out_ = shifted;
    finishReservoir(out_, M_c + M_p, s.wSum);
    setReservoirFlag(out_, kReservoirShiftFailed, prevValid && !(pc_xp > 0.0));
    setReservoirFlag(out_, kReservoirBackground, background);
    return out_;
}

#endif
