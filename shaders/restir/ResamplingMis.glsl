// ResamplingMis: the MIS weights Ghost ReSTIR's reuse passes resample with (docs/algorithms.md section 4, GRIS of Lin
// et al. 2022). Each function takes the targets a sample has in the domains involved (each already times the
// inverse shift's Jacobian, which is 1 for random replay) and the domains' confidences M. For every sample the
// weights of all techniques sum to one wherever one of them can produce it (tests/pathtracer/GhostReSTIRTest.cpp
// checks this on random inputs).
#ifndef GHOST_RESTIR_RESAMPLING_MIS_GLSL
#define GHOST_RESTIR_RESAMPLING_MIS_GLSL

// Generalized balance heuristic over two techniques: the weight of technique a for a sample whose targets are
// p_a (in a's domain) and p_b (in b's): M_a p_a / (M_a p_a + M_b p_b).
float balanceWeight2(float M_a, float p_a, float M_b, float p_b) {
    float d = M_a * p_a + M_b * p_b;
    return d > 0.0 ? M_a * p_a / d : 0.0;
}

// Pairwise MIS with a canonical technique c (confidence M_c) and k neighbours j (confidences M_j, summing with M_c
// to M_sum). Pair j weighs the canonical's share M_c / k against M_j with the balance heuristic; the pairs are
// weighted by their confidence pi_j = (M_c / k + M_j) / M_sum, which sum to one.
float pairwiseShare(float M_c, uint k, float M_j, float M_sum) { return (M_c / float(k) + M_j) / M_sum; }

// Neighbour j's weight for its own sample x_j (p_j: its target in its domain, p_c: in the canonical domain).
float pairwiseNeighbourWeight(float M_c, uint k, float M_j, float M_sum, float p_j, float p_c) {
    return pairwiseShare(M_c, k, M_j, M_sum) * balanceWeight2(M_j, p_j, M_c / float(k), p_c);
}

// Pair j's part of the canonical's weight for the canonical sample (p_c: its target here, p_j: in domain j). A
// neighbour that is no technique (M_j = 0), or a sample neither can produce, leaves the whole pair share.
float pairwiseCanonicalTerm(float M_c, uint k, float M_j, float M_sum, float p_c, float p_j) {
    float d = M_j * p_j + M_c / float(k) * p_c;
    float share = pairwiseShare(M_c, k, M_j, M_sum);
    return d > 0.0 ? share * (M_c / float(k)) * p_c / d : share;
}

// Defensive pairwise MIS (Spatial `mis: defensive`): the canonical keeps its own share M_c / M_sum whatever the
// neighbours' targets say, and pair j's share M_j / M_sum is split between the canonical (confidence M_c) and
// neighbour j (M_j) with the balance heuristic:
//   m_c(y) = M_c / M_sum + sum_j (M_j / M_sum) M_c p_c / (M_c p_c + M_j p_j),   m_j(y) = (M_j / M_sum) M_j p_j / (M_j p_j + M_c p_c)
// which sum to one for every sample. Where a neighbour's shifted target is a noisy estimate of the pixel's own
// (it carries a ratio of two transmittance estimates or a near reconnection's 1 / d^2), it bounds how much of the
// pixel's estimate the neighbours can move. Its part of the canonical's weight for the whole frame starts at
// defensiveCanonicalBase.
float defensiveCanonicalBase(float M_c, float M_sum) { return M_sum > 0.0 ? M_c / M_sum : 0.0; }
float defensiveNeighbourWeight(float M_c, float M_j, float M_sum, float p_j, float p_c) {
    return M_sum > 0.0 ? (M_j / M_sum) * balanceWeight2(M_j, p_j, M_c, p_c) : 0.0;
}
// Pair j's part of the canonical's weight (a neighbour that cannot produce the sample leaves the pair share).
float defensiveCanonicalTerm(float M_c, float M_j, float M_sum, float p_c, float p_j) {
    float d = M_c * p_c + M_j * p_j;
    float share = M_sum > 0.0 ? M_j / M_sum : 0.0;
    return d > 0.0 ? share * M_c * p_c / d : share;
}

#endif
