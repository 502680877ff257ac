#version 460
// GhostReSTIR-Spatial kernel: one round of spatial reuse, pairwise MIS with the canonical sample (the pixel's own
// reservoir) over k neighbours within a radius, each shifted here by the hybrid shift (restir/GhostShift.glsl;
// targets in another domain are taken times the shift's Jacobian, docs/algorithms.md section 4). Pair j weighs the canonical (confidence M_c / k) against neighbour j (M_j) with the balance
// heuristic, and the pairs themselves by their confidence pi_j = (M_c / k + M_j) / (M_c + sum M_j):
//   m_j(x_j) = pi_j M_j p_j(y_j) / (M_j p_j(y_j) + M_c / k p_c(x_j) J_j)                (x_j = y_j shifted here)
//   m_c(y_c) = sum_j pi_j (M_c / k) p_c(y_c) / (M_j p_j(y_c') J_c + M_c / k p_c(y_c))     (y_c' = y_c shifted to j)
// so that the weights of every sample sum to one; with pc.defensive the canonical keeps M_c / M_sum and each pair
// splits M_j / M_sum (restir/ResamplingMis.glsl, defensive pairwise MIS). Resampling weights w = m p_c J W; W_out = sum w / p_c(Y); M_out =
// M_c + sum M_j. A neighbour outside the image or on a background pixel (no surface and no medium on its camera
// ray: GBuffer.posW, gbuffer.glsl) is no technique (M_j = 0); background pixels keep their own sample, whose
// estimate has no variance there (another pixel's W would bring its noise in).
// Which neighbours, and who traces which shift (pc.pairing; ghost/SpatialReuse.glsl): independent (this kernel built
// with GHOST_SPATIAL_INDEPENDENT), the host dispatches pc.phase = 0 .. 2k - 1 (neighbour j: 2j shifts the canonical
// sample to j, 2j + 1 shifts j's sample here and combines it), then ghost/SpatialFinal.comp (the canonical and the
// final weight, no path code); shared (the default), neighbours are partners and each pair's two shifts are traced
// once: phase j shifts this pixel's sample to its partner j and leaves it in gShifts, and ghost/SpatialFinal.comp
// then combines neighbour j from the two records (the last with the canonical and the final weight). The shared
// kernel holds no combination code: on lavapipe a kernel costs all of its code per pixel, every branch included
// (README, What a kernel costs on lavapipe). One shift per dispatch, since a loop around several would itself be a
// top-level loop that the driver's limit cuts (limits.glsl).
// The running state per pixel is the output reservoir (the candidate chosen so far) and gState.
// With pc.expected (in the last round) the combinations also sum the neighbours' terms of the expected value of
// F(Y) W_out over the choice in gEstimateSum, and SpatialFinal.comp adds the canonical's and writes gEstimate: sum
// over the candidates of w_i F_i / p_c(x_i) = sum of m_i J_i W_i F_i (x_i shifted here, F_i its F here). Since p_c
// is the luminance of F, its luminance is sum w_i, F(Y) W_out's own; it differs only in colour, where it averages
// the candidates' instead of keeping one (a conditional expectation: never a larger variance, unbiased as F(Y) W_out
// is).
#include "restir/GhostShift.glsl"

#include "SpatialReuse.glsl"

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (any(greaterThanEqual(p, pc.size))) return;
    uint index = p.y * pc.size.x + p.x;
    GhostReservoir c = gInput.r[index];
    if (isBackground(p)) return;  // SpatialFinal.comp keeps its sample
    // Confidences of every technique (each dispatch recomputes the same neighbours).
    ivec2 ns[8];
    float Ms[8];
    float M_sum = neighboursOf(p, c.M, ns, Ms);
    PathCounters counters = pathCountersInit();
#ifndef GHOST_SPATIAL_INDEPENDENT
    // Shared: this pixel's sample to partner j (for both: the canonical's target there, this pixel's MIS weight, and
    // a candidate there, the partner's), whenever the partner is a technique's domain, whatever its own reservoir
    // holds, since this pixel is then a technique of the partner's. The one call of the path code.
    uint j = pc.phase;
    ShiftResult sh = noShift();
    if (reusableNeighbour(ns[j], p) && reservoirValid(c))
        sh = ghostShift(c, uvec2(ns[j]), pc.size, false, pc.retraceSuffix != 0u, counters);
    storeShiftRecord(j, index, sh);
#else
    // Independent: even phases shift the canonical sample to neighbour j, odd ones neighbour j's sample here.
    vec4 state = pc.phase == 0u ? initialSpatialState(c, M_sum) : gState.s[index];
    ReservoirStream s = ReservoirStream(state.x, 0.0);
    bool expected = pc.expected != 0u && pc.lastRound != 0u;
    bool toNeighbour = pc.phase % 2u == 0u;
    uint j = pc.phase / 2u;
    float M_j = Ms[j];
    GhostReservoir nb = emptyReservoir();
    if (M_j > 0.0) nb = gInput.r[uint(ns[j].y) * pc.size.x + uint(ns[j].x)];
    // The one call of the path code (each call site inlines a whole path).
    ShiftResult sh = noShift();
    if (M_j > 0.0 && reservoirValid(toNeighbour ? c : nb))
        sh = ghostShift(toNeighbour ? c : nb, toNeighbour ? uvec2(ns[j]) : p, pc.size, false, pc.retraceSuffix != 0u,
                        counters);
    if (toNeighbour) {
        // p_j(T^-1(y_c)) |J|, kept in state.w for the next phase.
        if (M_j > 0.0) {
            state.w = ghostTargetPdf(sh.F) * sh.J;
            if (reservoirValid(c)) {
                GHOST_COUNT_SHIFT(gStats.counters, kReuseInverseShifts, sh.outcome, reservoirHasJacobian(c), c.pHat,
                                  state.w);
            }
        }
    } else {
        Rng choice = spatialChoiceStream(p, pc.phase);
        combineNeighbour(index, c, nb, j, M_j, M_sum, sh, shiftedReservoir(nb, sh), state.w, state, s, choice,
                         expected);
    }
    gState.s[index] = state;
#endif
    GHOST_ADD_COUNT64(gStats.counters, 2u, counters.collisions);
    GHOST_COUNT_CUTS(gStats.counters, 4u);
    GHOST_COUNT_SHIFT_COST(gStats.counters, kReuseCost, counters);
}
