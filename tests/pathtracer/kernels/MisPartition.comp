#version 460
// MisPartition: the resampling MIS weights of shaders/restir/ResamplingMis.glsl on random inputs, summed over
// every technique for one sample (GhostReSTIRTest.cpp). Per thread: k in [1, 8] neighbours, confidences M (some
// zero: no technique), the sample's targets in every domain (some zero: that domain cannot produce it).
//   out[2i]     sum of the pairwise weights (canonical + k neighbours), or -1 when no technique can produce it
//   out[2i + 1] sum of the two balance-heuristic weights (temporal), or -1 likewise
//   out[2 count + i] sum of the defensive pairwise weights, or -1 likewise
#include "rng.glsl"
#include "restir/ResamplingMis.glsl"

layout(local_size_x = 64) in;
layout(set = 0, binding = 0, std430) writeonly buffer Out { float values[]; } gOut;
layout(push_constant) uniform Push { uint count; } pc;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= pc.count) return;
    Rng r = rngCreate(uvec2(i, 7u), 0u, 0u, 0u, 3u);
    uint k = 1u + uint(rngNext(r) * 8.0);
    float M_c = 1.0 + floor(rngNext(r) * 30.0);
    float M[8], p[8];
    float M_sum = M_c;
    float p_c = rngNext(r) < 0.2 ? 0.0 : rngNext(r) * 10.0;
    bool producible = p_c > 0.0;
    for (uint j = 0u; j < k; ++j) {
        M[j] = rngNext(r) < 0.25 ? 0.0 : 1.0 + floor(rngNext(r) * 30.0);
        p[j] = rngNext(r) < 0.3 ? 0.0 : rngNext(r) * 10.0;
        M_sum += M[j];
        producible = producible || (M[j] > 0.0 && p[j] > 0.0);
    }
    float sum = 0.0;
    for (uint j = 0u; j < k; ++j) {
        sum += pairwiseCanonicalTerm(M_c, k, M[j], M_sum, p_c, p[j]);
        sum += pairwiseNeighbourWeight(M_c, k, M[j], M_sum, p[j], p_c);
    }
    gOut.values[2u * i] = producible ? sum : -1.0;
    float defensive = defensiveCanonicalBase(M_c, M_sum);
    for (uint j = 0u; j < k; ++j) {
        defensive += defensiveCanonicalTerm(M_c, M[j], M_sum, p_c, p[j]);
        defensive += defensiveNeighbourWeight(M_c, M[j], M_sum, p[j], p_c);
    }
    gOut.values[2u * pc.count + i] = producible ? defensive : -1.0;
    float M_p = M[0];
    bool producible2 = (p_c > 0.0) || (M_p > 0.0 && p[0] > 0.0);
    gOut.values[2u * i + 1u] = producible2 ? balanceWeight2(M_c, p_c, M_p, p[0]) + balanceWeight2(M_p, p[0], M_c, p_c) : -1.0;
}
