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
// they apply. With `expected`, the result keeps the expected estimate of this choice (reservoirEstimate):
// sum_i w_i F_i / p_c(x_i) = m_c W_c F_c + m_p |J| W_p F_p. Under the identity shift (`identity`) both weights are
// the constants M_c / (M_c + M_p) and M_p / (M_c + M_p) whatever the samples, so each candidate's F W there may be
// replaced by its own expected estimate (its conditional expectation): the colour is then a running mean over the
// whole history, as the luminance already is.
// With `defensive` (Temporal.mis: defensive, in frames that shift) the weights are m_c = a + (1 - a) b_c and m_p =
// (1 - a) b_p, b the balance heuristic above and a = M_c / (M_c + M_p) (still a partition of unity): the canonical's
// share a does not depend on the samples, so its a W_c F_c is replaced by a H_c, the canonical's expected estimate
// (Initial's: all its paths' events), and the rest (m_c - a) W_c F_c stays non-negative.
GhostReservoir temporalCombine(GhostReservoir c, GhostReservoir prev, GhostReservoir shifted, float maxHistory,
                               float pp_yc, float pp_yp, float pc_xp, float pc_xp_mis, uvec2 p, uint frame,
                               uint seed, bool background, bool identity, bool expected, bool defensive) {
    float M_c = c.M, M_p = min(prev.M, maxHistory * c.M);
    bool prevValid = reservoirValid(prev);
    Rng choice = rngSegment(pathStreamSalted(p, frame, 1u, seed, kSaltReSTIRReuse), 0u);
    // The confidences' shares: the identity's weights, and with `defensive` the canonical's share.
    float a = M_c / max(M_c + M_p, 1e-30), b = M_p / max(M_c + M_p, 1e-30);
    float base = defensive && !identity ? a : 0.0;
    float m_c = base + (1.0 - base) * balanceWeight2(M_c, c.pHat, M_p, pp_yc);
    float m_p = prevValid && pp_yp > 0.0 ? (1.0 - base) * balanceWeight2(M_p, pp_yp, M_c, pc_xp_mis) : 0.0;
    ReservoirStream s = ReservoirStream(0.0, 0.0);
    GhostReservoir out_ = c;
    float w_c = m_c * c.pHat * c.W, w_p = m_p * pc_xp * prev.W;
    streamCandidate(s, w_c, rngNext(choice));
    if (streamCandidate(s, w_p, rngNext(choice))) out_ = shifted;
    vec3 H = base > 0.0 ? base * reservoirEstimate(c) : vec3(0.0);  // the defensive share
    if (w_c > 0.0) H += identity ? m_c * reservoirEstimate(c) : (m_c - base) * c.W * c.F;
    if (w_p > 0.0) H += identity ? m_p * reservoirEstimate(prev) : w_p * shifted.F / ghostTargetPdf(shifted.F);
    finishReservoir(out_, M_c + M_p, s.wSum);
    setReservoirColour(out_, H, expected);
    // The colour's confidence from the confidences' shares whatever the samples (the identity's weights; a shift's
    // weights depend on the samples, and there each candidate brings its own sample's colour, one path; without
    // `expected` the colour is the chosen sample's).
    float paths = !expected ? 1.0
                : identity  ? meanColourPaths(a, reservoirColourPaths(c), b, reservoirColourPaths(prev))
                : base > 0.0 ? meanColourPaths(base, reservoirColourPaths(c), 1.0 - base, 1.0)
                            : meanColourPaths(a, 1.0, b, 1.0);
    setReservoirColourPaths(out_, paths);
    setReservoirFlag(out_, kReservoirShiftFailed, prevValid && !(pc_xp > 0.0));
    setReservoirFlag(out_, kReservoirBackground, background);
    return out_;
}

#endif
