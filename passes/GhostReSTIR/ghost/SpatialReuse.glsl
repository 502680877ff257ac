// SpatialReuse: the parts of Ghost ReSTIR's spatial reuse that trace nothing, shared by ghost/Spatial.comp (the
// dispatches that trace the shifts) and ghost/SpatialFinal.comp (the last one): which neighbours a pixel reuses from,
// how much each counts, and (pairing: shared) the combination of a neighbour whose two shifts earlier dispatches
// traced and left in gShifts.
//
// Pairing. `independent`: each pixel draws its k neighbours uniformly on a disk of radius pc.radius and traces both
// shifts of each pair itself (the neighbour's sample here, its own sample there: 2k shifts per pixel). `shared`: the
// neighbours are partners, the j-th partner of p being p's partner in the j-th random perfect matching of the
// frame and round, so that p is its partner's j-th partner too. The pair's two shifts are then the same two for both
// pixels, and each is traced once: every pixel shifts its own sample to its partner (one shift per neighbour, k per
// pixel), which gives the pixel its canonical's target there and the partner its candidate. The matching pairs the
// cells of square tiles of side 2^pc.tileBits (the tiles translated at random each time) by a keyed bijection of the
// tile's cells: partner(i) = sigma^-1(sigma(i) xor 1). Neither pairing depends on a sample, so the MIS weights stay a
// partition of unity for the neighbours chosen (docs/algorithms.md section 4).
#ifndef GHOST_SPATIAL_REUSE_GLSL
#define GHOST_SPATIAL_REUSE_GLSL

#include "pathStreams.glsl"
#include "restir/ResamplingMis.glsl"
#include "restir/ShiftOutcome.glsl"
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

// Whether pixel n (of pixel p) can be a technique: inside the image, not p, not a background pixel.
bool reusableNeighbour(ivec2 n, uvec2 p) {
    return all(greaterThanEqual(n, ivec2(0))) && all(lessThan(n, ivec2(pc.size))) && !all(equal(uvec2(n), p)) &&
           !isBackground(uvec2(n));
}

// pairing: independent. Neighbour j of p this frame and round: uniform on the disk of radius pc.radius.
ivec2 diskNeighbour(uvec2 p, uint j) {
    Rng r = rngSegment(pathStreamSalted(p, pc.frame, 2u + pc.round, pc.seed, kSaltReSTIRReuse), 1u + j);
    vec2 u = rngNext2(r);
    float radius = max(1.0, pc.radius * sqrt(u.x)), phi = 2.0 * kPi * u.y;
    return ivec2(floor(vec2(p) + 0.5 + radius * vec2(cos(phi), sin(phi))));
}

// A keyed bijection of [0, 2^(2h)) (mask = 2^(2h) - 1): odd multiply and add, a xor-shift by h (its own inverse on
// 2h bits), odd multiply and add; and its inverse.
uint oddInverse(uint a) {
    uint inv = a;  // right to 3 bits; each Newton step doubles them (mod 2^32)
    for (uint i = 0u; i < 4u; ++i) inv *= 2u - a * inv;
    return inv;
}
uint tileMix(uint x, uvec4 key, uint mask, uint h) {
    x = (x * (key.x | 1u) + key.y) & mask;
    x ^= x >> h;
    return (x * (key.z | 1u) + key.w) & mask;
}
uint tileUnmix(uint y, uvec4 key, uint mask, uint h) {
    y = ((y - key.w) * oddInverse(key.z | 1u)) & mask;
    y ^= y >> h;
    return ((y - key.y) * oddInverse(key.x | 1u)) & mask;
}

// pairing: shared. p's partner in the j-th matching of this frame and round (an involution of the pixel grid; never p
// itself; it may lie off the image).
ivec2 pairedNeighbour(uvec2 p, uint j) {
    uint h = pc.tileBits, side = 1u << h, mask = (1u << (2u * h)) - 1u;
    uvec4 g = pcg4d(uvec4(pc.frame, pc.round * 8u + j, pc.seed, kSaltReSTIRReuse ^ 0x50414952u));
    uvec2 t = g.xy & (side - 1u);  // the tiles' translation
    uvec2 q = p + t, tile = q >> h, local = q & (side - 1u);
    uvec4 key = pcg4d(uvec4(tile, g.z, g.w));
    uint partner = tileUnmix(tileMix((local.y << h) | local.x, key, mask, h) ^ 1u, key, mask, h);
    return ivec2((tile << h) + uvec2(partner & (side - 1u), partner >> h)) - ivec2(t);
}

// Neighbour j of p and its confidence M_j (0: no technique).
ivec2 neighbourOf(uvec2 p, uint j, out float M_j) {
    ivec2 n = pc.pairing != 0u ? pairedNeighbour(p, j) : diskNeighbour(p, j);
    M_j = reusableNeighbour(n, p) ? neighbourConfidence(gInput.r[uint(n.y) * pc.size.x + uint(n.x)].M) : 0.0;
    return n;
}

// The neighbours of p this round, their confidences and the sum of all confidences with the canonical's.
float neighboursOf(uvec2 p, float M_c, out ivec2 ns[8], out float Ms[8]) {
    float M_sum = M_c;
    for (uint j = 0u; j < pc.neighbours; ++j) {
        ns[j] = neighbourOf(p, j, Ms[j]);
        M_sum += Ms[j];
    }
    return M_sum;
}

// The first value of the per-pixel state (SpatialBindings.glsl gState).
vec4 initialSpatialState(GhostReservoir c, float M_sum) {
    return vec4(0.0, pc.defensive != 0u ? defensiveCanonicalBase(c.M, M_sum) : 0.0, c.M, 0.0);
}

// The stream of a resampling decision: neighbour j's candidate 2j + 1, the canonical's 2k.
Rng spatialChoiceStream(uvec2 p, uint decision) {
    return rngSegment(pathStreamSalted(p, pc.frame, 2u + pc.round, pc.seed, kSaltReSTIRReuse), 100u + decision);
}

// One candidate's part of the expected estimate (pc.expected, last round), summed per pixel in gEstimateSum.
void addEstimate(uint index, uint j, vec3 contribution) {
    vec4 sum = j == 0u ? vec4(0.0) : gEstimateSum.s[index];
    if (isFiniteVec(contribution)) sum.xyz += contribution;
    gEstimateSum.s[index] = sum;
}

// Neighbour j's sample x_j shifted here (s_j: its F and Jacobian here) as a candidate, with p_j(T^-1 x_c) J_c, the
// canonical sample's target in j's domain (pj_yc): its resampling weight, the canonical's MIS term of pair j, the
// counts.
void combineNeighbour(uint index, GhostReservoir c, GhostReservoir nb, uint j, float M_j, float M_sum, ShiftResult s_j,
                      GhostReservoir shifted, float pj_yc, inout vec4 state, inout ReservoirStream s,
                      inout Rng choice, bool expected) {
    vec3 F_j = s_j.F;
    float J_j = s_j.J;
    vec3 contribution = vec3(0.0);  // m_j J_j W_j F_j
    if (M_j > 0.0) {
        float pc_xj = ghostTargetPdf(F_j) * J_j;
        float m_j = !reservoirValid(nb) ? 0.0
            : pc.defensive != 0u ? defensiveNeighbourWeight(c.M, M_j, M_sum, nb.pHat, pc_xj)
                                 : pairwiseNeighbourWeight(c.M, pc.neighbours, M_j, M_sum, nb.pHat, pc_xj);
        if (streamCandidate(s, m_j * pc_xj * nb.W, rngNext(choice))) gOutput.r[index] = shifted;
        if (m_j * pc_xj * nb.W > 0.0) contribution = m_j * J_j * nb.W * F_j;
        state.y += pc.defensive != 0u ? defensiveCanonicalTerm(c.M, M_j, M_sum, c.pHat, pj_yc)
                                      : pairwiseCanonicalTerm(c.M, pc.neighbours, M_j, M_sum, c.pHat, pj_yc);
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
    } else {
        // Not a technique: its pair's share goes to the canonical.
        if (pc.defensive == 0u) state.y += pairwiseCanonicalTerm(c.M, pc.neighbours, 0.0, M_sum, c.pHat, 0.0);
        atomicAdd(gStats.counters[kReuseForwardShifts + kShiftNoNeighbour], 1u);
    }
    state.x = s.wSum;
    if (expected) addEstimate(index, j, contribution);
}

// pairing: shared. What pixel `index` left in gShifts after shifting its own sample to its j-th partner (slot j % 2:
// the dispatches alternate two slots): the ShiftResult without the reconnection segment's values, which only the
// shifting dispatch uses.
uint shiftRecordBase(uint j, uint index) { return 3u * ((j & 1u) * pc.size.x * pc.size.y + index); }
void storeShiftRecord(uint j, uint index, ShiftResult r) {
    uint b = shiftRecordBase(j, index);
    gShifts.s[b] = vec4(r.F, r.J);
    gShifts.s[b + 1u] = vec4(r.x, r.jacobian);
    gShifts.s[b + 2u] = vec4(r.suffix, uintBitsToFloat(r.outcome));
}
ShiftResult loadShiftRecord(uint j, uint index) {
    uint b = shiftRecordBase(j, index);
    vec4 a = gShifts.s[b], m = gShifts.s[b + 1u], z = gShifts.s[b + 2u];
    ShiftResult r = noShift();
    r.F = a.xyz, r.J = a.w, r.x = m.xyz, r.jacobian = m.w, r.suffix = z.xyz, r.outcome = floatBitsToUint(z.w);
    return r;
}

// pairing: shared. Combines neighbour j (n, confidence M_j) from the two records: the partner's (its sample shifted
// here) and this pixel's own (its sample shifted there), with the inverse shift's count.
void combineSharedNeighbour(uvec2 p, uint index, GhostReservoir c, ivec2 n, uint j, float M_j, float M_sum,
                            inout vec4 state, inout ReservoirStream s, inout Rng choice, bool expected) {
    GhostReservoir nb = emptyReservoir(), shifted = emptyReservoir();
    ShiftResult there = noShift();
    float pj_yc = 0.0;
    if (M_j > 0.0) {
        uint ni = uint(n.y) * pc.size.x + uint(n.x);
        nb = gInput.r[ni];
        // The partner's record is its sample shifted here only if this pixel is its partner too (an involution).
        if (any(notEqual(pairedNeighbour(uvec2(n), j), ivec2(p)))) atomicAdd(gStats.counters[6u + kCutCount], 1u);
        ShiftResult own = loadShiftRecord(j, index);
        pj_yc = ghostTargetPdf(own.F) * own.J;
        if (reservoirValid(c))
            GHOST_COUNT_SHIFT(gStats.counters, kReuseInverseShifts, own.outcome, reservoirHasJacobian(c), c.pHat, pj_yc);
        if (reservoirValid(nb)) {
            there = loadShiftRecord(j, ni);
            shifted = shiftedReservoir(nb, there);
        }
    }
    combineNeighbour(index, c, nb, j, M_j, M_sum, there, shifted, pj_yc, state, s, choice, expected);
}

#endif
