#version 460
// RngStreams: draws of per-segment streams: thread i takes stream (pixel i % 64, i / 64), frame, path 0,
// segment pc.segment, and writes pc.draws uniforms; thread i also replays draw pc.replay of its stream.
#include "rng.glsl"

layout(local_size_x = 64) in;
layout(set = 0, binding = 0, std430) writeonly buffer Out { float values[]; } gOut;
layout(push_constant) uniform Push { uint count; uint draws; uint frame; uint segment; uint seed; uint replay; } pc;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= pc.count) return;
    Rng r = rngCreate(uvec2(i % 64u, i / 64u), pc.frame, 0u, pc.segment, pc.seed);
    for (uint k = 0u; k < pc.draws; ++k) gOut.values[i * (pc.draws + 1u) + k] = rngNext(r);
    rngSkipTo(r, pc.replay);
    gOut.values[i * (pc.draws + 1u) + pc.draws] = rngNext(r);
}
