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
// The host dispatches pc.phase = 0 .. 2k - 1 (neighbour j: 2j shifts the canonical sample to j, 2j + 1 shifts j's
// sample here) and then ghost/SpatialFinal.comp (pc.phase = 2k: the canonical and the final weight, no path code):
// one shift per dispatch, since a loop around several would itself be a top-level loop that the driver's limit cuts
// (limits.glsl).
// The running state per pixel is the output reservoir (the candidate chosen so far) and gState.
// With pc.expected (in the last round) the neighbour phases also sum the neighbours' terms of the expected value of
// F(Y) W_out over the choice in gEstimateSum, and SpatialFinal.comp adds the canonical's and writes gEstimate: sum
// over the candidates of w_i F_i / p_c(x_i) = sum of m_i J_i W_i F_i (x_i shifted here, F_i its F here). Since p_c
// is the luminance of F, its luminance is sum w_i, F(Y) W_out's own; it differs only in colour, where it averages
// the candidates' instead of keeping one (a conditional expectation: never a larger variance, unbiased as F(Y) W_out
// is).
#include "restir/GhostShift.glsl"
#include "restir/ResamplingMis.glsl"

#include "SpatialBindings.glsl"

// A neighbour's confidence as this pixel's technique. Its reservoir estimates its own pixel with the variance of M_j
// candidates, sigma^2 / M_j, and the shift to this pixel adds a variance s^2 of its own (the shifted target is not
// the pixel's: a ratio of transmittance estimates, a near reconnection's 1 / d^2, another integrand), so as an
// estimate of this pixel it is worth sigma^2 / (sigma^2 / M_j + s^2) = M_j K / (M_j + K) candidates, K = sigma^2 /
// s^2: a long history stops counting past K. The canonical has no shift. A constant per reservoir, the same in
// every weight that uses it, so the weights stay a partition of unity (README, Reuse ablation).
float neighbourConfidence(float M_j) {
    return pc.neighbourConfidence > 0.0 && M_j > 0.0 ? M_j * pc.neighbourConfidence / (M_j + pc.neighbourConfidence) : M_j;
}

// Neighbour j of pixel p this frame and round (uniform on the disk of radius pc.radius, never p itself), and its
// confidence (0: no technique).
uvec2 neighbourPixel(uvec2 p, uint j, out float M_j) {
    Rng r = rngSegment(pathStreamSalted(p, pc.frame, 2u + pc.round, pc.seed, kSaltReSTIRReuse), 1u + j);
    vec2 u = rngNext2(r);
    float radius = max(1.0, pc.radius * sqrt(u.x)), phi = 2.0 * kPi * u.y;
    ivec2 n = ivec2(floor(vec2(p) + 0.5 + radius * vec2(cos(phi), sin(phi))));
    M_j = 0.0;
    if (any(lessThan(n, ivec2(0))) || any(greaterThanEqual(n, ivec2(pc.size))) || all(equal(uvec2(n), p))) return p;
    if (isBackground(uvec2(n))) return p;
    M_j = neighbourConfidence(gInput.r[uint(n.y) * pc.size.x + uint(n.x)].M);
    return uvec2(n);
}

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (any(greaterThanEqual(p, pc.size))) return;
    uint index = p.y * pc.size.x + p.x;
    GhostReservoir c = gInput.r[index];
    if (isBackground(p)) return;  // SpatialFinal.comp keeps its sample
    // Confidences of every technique (each dispatch recomputes the same neighbours).
    float Ms[8];
    uvec2 ns[8];
    float M_sum = c.M;
    for (uint j = 0u; j < pc.neighbours; ++j) {
        ns[j] = neighbourPixel(p, j, Ms[j]);
        M_sum += Ms[j];
    }
    vec4 state = pc.phase == 0u
        ? vec4(0.0, pc.defensive != 0u ? defensiveCanonicalBase(c.M, M_sum) : 0.0, c.M, 0.0) : gState.s[index];
    Rng choice = rngSegment(pathStreamSalted(p, pc.frame, 2u + pc.round, pc.seed, kSaltReSTIRReuse), 100u + pc.phase);
    ReservoirStream s = ReservoirStream(state.x, 0.0);
    PathCounters counters = pathCountersInit();
    bool expected = pc.expected != 0u && pc.lastRound != 0u;

    vec3 contribution = vec3(0.0);  // m_j J_j W_j F_j of neighbour j's sample here (odd phases)
    uint j = pc.phase / 2u;
    float M_j = Ms[j];
    bool toNeighbour = pc.phase % 2u == 0u;
    GhostReservoir nb = gInput.r[ns[j].y * pc.size.x + ns[j].x];
    // The one call of the path code (each call site inlines a whole path): even phases shift the canonical
    // sample to neighbour j, odd ones neighbour j's sample here.
    ShiftResult sh;
    sh.F = vec3(0.0), sh.J = 0.0;
    if (M_j > 0.0 && reservoirValid(toNeighbour ? c : nb))
        sh = ghostShift(toNeighbour ? c : nb, toNeighbour ? ns[j] : p, pc.size, false, pc.retraceSuffix != 0u,
                        counters);
    if (M_j > 0.0 && toNeighbour) {
        // p_j(T^-1(y_c)) |J|, kept in state.w for the next phase.
        state.w = ghostTargetPdf(sh.F) * sh.J;
        if (reservoirValid(c)) {
            GHOST_COUNT_SHIFT(gStats.counters, kReuseInverseShifts, sh.outcome, reservoirHasJacobian(c), c.pHat, state.w);
        }
    } else if (M_j > 0.0) {
        // Neighbour j's sample here: p_c(T(x_j)) |J|; its resampling weight and the canonical's term.
        ShiftResult s_j = sh;
        float pc_xj = ghostTargetPdf(s_j.F) * s_j.J;
        float m_j = !reservoirValid(nb) ? 0.0
            : pc.defensive != 0u ? defensiveNeighbourWeight(c.M, M_j, M_sum, nb.pHat, pc_xj)
                                 : pairwiseNeighbourWeight(c.M, pc.neighbours, M_j, M_sum, nb.pHat, pc_xj);
        if (streamCandidate(s, m_j * pc_xj * nb.W, rngNext(choice))) gOutput.r[index] = shiftedReservoir(nb, s_j);
        if (m_j * pc_xj * nb.W > 0.0) contribution = m_j * s_j.J * nb.W * s_j.F;
        state.y += pc.defensive != 0u ? defensiveCanonicalTerm(c.M, M_j, M_sum, c.pHat, state.w)
                                      : pairwiseCanonicalTerm(c.M, pc.neighbours, M_j, M_sum, c.pHat, state.w);
        state.z += M_j;
        if (reservoirValid(nb)) {
            GHOST_COUNT_SHIFT(gStats.counters, kReuseForwardShifts, s_j.outcome, reservoirHasJacobian(nb), nb.pHat, pc_xj);
            atomicAdd(gStats.counters[0], 1u);
            if (!(pc_xj > 0.0)) atomicAdd(gStats.counters[1], 1u);
            if (reservoirK(nb) != 0u) {
                atomicAdd(gStats.counters[4u + kCutCount], 1u);
                if (!(pc_xj > 0.0)) atomicAdd(gStats.counters[5u + kCutCount], 1u);
            }
        }
    } else if (pc.phase % 2u == 1u) {
        // Not a technique: its pair's share goes to the canonical.
        if (pc.defensive == 0u) state.y += pairwiseCanonicalTerm(c.M, pc.neighbours, 0.0, M_sum, c.pHat, 0.0);
        atomicAdd(gStats.counters[kReuseForwardShifts + kShiftNoNeighbour], 1u);
    }
    state.x = s.wSum;
    gState.s[index] = state;
    if (expected && pc.phase % 2u == 1u) {
        vec4 sum = pc.phase == 1u ? vec4(0.0) : gEstimateSum.s[index];
        if (isFiniteVec(contribution)) sum.xyz += contribution;
        gEstimateSum.s[index] = sum;
    }
    GHOST_ADD_COUNT64(gStats.counters, 2u, counters.collisions);
    GHOST_COUNT_CUTS(gStats.counters, 4u);
    GHOST_COUNT_SHIFT_COST(gStats.counters, kReuseCost, counters);
}
