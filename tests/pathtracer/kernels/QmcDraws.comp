#version 460
// QmcDraws: the PathTracer's low-discrepancy draws (GHOST_QMC_SAMPLER, shaders/qmc.glsl) through the stream API
// the path sampler uses, for PathTracerTest.cpp. Invocation (i, s) is sample i of "pixel" s: the stream of segment
// 1 of rngWithQmc(rngCreate(...), seed of s, i), drawn as the sampler draws a vertex: a 2D pair, a 1D draw, a 2D
// pair, three more 1D draws, then draw 8 (past kQmcDraws: hashed).
//   out[0..1] the first pair, out[2] the 1D draw, out[3..4] the second pair, out[5] draw 8
// The pixel seed depends on s only and the stream keys on (s, i) as the PathTracer's do on (pixel, path index).
#define GHOST_QMC_SAMPLER
#include "rng.glsl"

layout(local_size_x = 64) in;
layout(set = 0, binding = 0, std430) writeonly buffer Out { float values[]; } gOut;
layout(push_constant) uniform Push { uint samples; uint streams; uint seed; } pc;

const uint kStride = 6u;

void main() {
    uint i = gl_GlobalInvocationID.x, s = gl_GlobalInvocationID.y;
    if (i >= pc.samples || s >= pc.streams) return;
    Rng path = rngWithQmc(rngCreate(uvec2(s, 7u), i / 16u, i % 16u, 0u, pc.seed), pcg4d(uvec4(s, pc.seed, 1u, 2u)).x, i);
    Rng r = rngSegment(path, 1u);
    vec2 a = rngNext2(r);
    float b = rngNext(r);
    vec2 c = rngNext2(r);
    rngNext(r), rngNext(r), rngNext(r);
    float h = rngNext(r);  // draw 8
    uint o = (s * pc.samples + i) * kStride;
    gOut.values[o] = a.x, gOut.values[o + 1u] = a.y, gOut.values[o + 2u] = b;
    gOut.values[o + 3u] = c.x, gOut.values[o + 4u] = c.y, gOut.values[o + 5u] = h;
}
