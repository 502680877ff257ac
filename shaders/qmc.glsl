// qmc: the PathTracer's low-discrepancy draws (`sampler: sobol`, GHOST_QMC_SAMPLER): Owen-scrambled Sobol points
// with a shuffled index per pixel and per draw, after Burley 2020 ("Practical Hash-based Owen Scrambling", JCGT 9(4)).
//
// Each draw position of a stream (rng.glsl: the draw counter c of one decision's stream) has its own randomized
// sequence over the samples of a pixel: the sample's index i in the pixel (frame * spp + path index) is shuffled by
// a nested uniform scramble, and the point of the first two Sobol dimensions (a (0,2)-sequence) at the shuffled
// index is Owen-scrambled per dimension, all seeded by a hash of the stream's per-pixel seed and c. A 1D draw takes
// dimension 0 (van der Corput), a 2D draw (rngNext2) both, so every pair the sampler draws together (sub-pixel
// position, light point, direction) is stratified in 2D over the pixel's samples, and every 1D draw in 1D. Draws of
// different positions are randomized independently ("padding"), so each sample's draws are jointly uniform and
// independent, which keeps every estimator unbiased; what changes is that a pixel's samples are spread evenly.
// The scrambles are Laine-Karras style hashes: each output bit depends only on the more significant digits, so a
// scrambled aligned block of 2^k indices is again such a block and the first 2^k points of a pixel keep the net's
// stratification.
// Included by rng.glsl (after pcg4d and rngUnitFloat, which it uses) when GHOST_QMC_SAMPLER is defined.
#ifndef GHOST_QMC_GLSL
#define GHOST_QMC_GLSL

#extension GL_EXT_control_flow_attributes : require

const uint kNoQmc = 0xffffffffu;  // Rng.qmcIndex of a stream that only hashes

// An Owen scramble of a 32-bit fixed-point fraction (bit 31 is 1/2): flips each digit by a hash of the more
// significant ones. In the bit-reversed domain a more significant digit is a lower bit, and x += seed and
// x ^= x * even constant change each bit only as a function of the lower ones.
uint qmcNestedUniformScramble(uint x, uint seed) {
    x = bitfieldReverse(x);
    x += seed;
    x ^= x * 0x6c50b47cu;
    x ^= x * 0xb82f1e52u;
    x ^= x * 0xc7afe638u;
    x ^= x * 0x8d22f6e6u;
    return bitfieldReverse(x);
}

// Sobol dimension 1 (primitive polynomial x + 1, m = 1): direction v_0 = 1/2, v_j = v_{j-1} ^ (v_{j-1} >> 1).
// Unrolled: every iteration of a loop counts against lavapipe's loop limiter (limits.glsl).
uint qmcSobol1(uint i) {
    uint v = 0x80000000u, x = 0u;
    [[unroll]] for (uint j = 0u; j < 32u; ++j) {
        if ((i & (1u << j)) != 0u) x ^= v;
        v ^= v >> 1u;
    }
    return x;
}

// The seeds of draw position `draw` of a stream: index shuffle, dimension 0 and dimension 1 scrambles.
uvec3 qmcSeeds(uint streamSeed, uint draw) { return pcg4d(uvec4(streamSeed, draw, 0x51ed270bu, 0x2c1b3c6du)).xyz; }

float qmcSample1(uint index, uint streamSeed, uint draw) {
    uvec3 s = qmcSeeds(streamSeed, draw);
    uint i = qmcNestedUniformScramble(index, s.x);
    return rngUnitFloat(qmcNestedUniformScramble(bitfieldReverse(i), s.y));
}

vec2 qmcSample2(uint index, uint streamSeed, uint draw) {
    uvec3 s = qmcSeeds(streamSeed, draw);
    uint i = qmcNestedUniformScramble(index, s.x);
    return vec2(rngUnitFloat(qmcNestedUniformScramble(bitfieldReverse(i), s.y)),
                rngUnitFloat(qmcNestedUniformScramble(qmcSobol1(i), s.z)));
}

#endif
