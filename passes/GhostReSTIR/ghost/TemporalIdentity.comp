#version 460
// GhostReSTIR-Temporal kernel for a frame whose camera and medium did not change (the host's staticShift:
// identity; ghost/Temporal.comp is the general kernel and states the weights). Then the previous pixel is this
// pixel and its domain this pixel's domain (the path a sample's random numbers and reconnection data give is the
// same under the same camera and scene), so the shift is the identity map with J = 1: p_c(x_p) = p_p(y_p) and
// p_p(y_c') = p_c(y_c) are the targets stored with the two samples, the weights reduce to the confidences' ratio,
// and no path is traced. A G-buffer with jitter on gives a still camera a motion of up to half a pixel, which is
// not a move: the previous pixel is taken as this one whatever the motion vector says. The background rule is
// Temporal.comp's. Counters: [0] pixels with a previous sample (the other words of Temporal.comp's layout stay 0:
// an identity is no shift).
#include "gbuffer.glsl"
#include "TemporalCombine.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, std430) buffer Current { GhostReservoir r[]; } gCurrent;
layout(set = 0, binding = 1, std430) readonly buffer Previous { GhostReservoir r[]; } gPrevious;
layout(set = 0, binding = 5) uniform sampler2D gPosW;
layout(set = 0, binding = 4, std430) buffer Stats { uint counters[]; } gStats;
layout(push_constant) uniform Push {
    uvec2 size;
    uint frame;
    uint seed;
    uint historyValid;
    float maxHistory;  // previous M capped at maxHistory * M_c
    uint expected;     // keep the expected estimate's colour (Temporal `estimate: expected`)
} pc;

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (any(greaterThanEqual(p, pc.size))) return;
    uint index = p.y * pc.size.x + p.x;
    bool background = gbufferIsBackground(texelFetch(gPosW, ivec2(p), 0).w);
    GhostReservoir c = gCurrent.r[index];
    GhostReservoir prev = emptyReservoir();
    if (pc.historyValid != 0u) prev = gPrevious.r[index];
    if (pc.historyValid == 0u || (background && (reservoirFlags(prev) & kReservoirBackground) == 0u)) {
        setReservoirFlag(c, kReservoirBackground, background);
        gCurrent.r[index] = c;
        return;
    }
    // The previous sample as the identity leaves it (shiftedReservoir with J = 1 keeps F, x, its Jacobian side and
    // suffix; flagged as shifted, as a traced shift would flag it). Its expected estimate is this domain's too.
    GhostReservoir shifted = prev;
    setReservoirFlag(shifted, kReservoirShifted, true);
    bool prevValid = reservoirValid(prev);
    float pp_yc = reservoirValid(c) ? c.pHat : 0.0;
    float pHatPrev = prevValid ? prev.pHat : 0.0;
    gCurrent.r[index] = temporalCombine(c, prev, shifted, pc.maxHistory, pp_yc, pHatPrev, pHatPrev, pHatPrev, p,
                                        pc.frame, pc.seed, background, true, pc.expected != 0u, false);
    if (prevValid) atomicAdd(gStats.counters[0], 1u);
}
