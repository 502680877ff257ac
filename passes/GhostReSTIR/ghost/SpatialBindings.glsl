// SpatialBindings: what the two kernels of Ghost ReSTIR's spatial reuse share: ghost/Spatial.comp (the neighbour
// phases, which trace the shifts; it states the weights), ghost/SpatialFinal.comp (the combinations of shared pairs,
// the canonical candidate and the final weight, no path code) and ghost/SpatialReuse.glsl (their common code). One set of bindings and one push-constant block, which
// the host (ghost/GhostSpatial.cpp, GhostReSTIRSpatial.cpp) sets the same way for both.
#ifndef GHOST_SPATIAL_BINDINGS_GLSL
#define GHOST_SPATIAL_BINDINGS_GLSL

#include "restir/GhostReservoir.glsl"
#include "gbuffer.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, std430) readonly buffer Input { GhostReservoir r[]; } gInput;
layout(set = 0, binding = 1, std430) buffer Output { GhostReservoir r[]; } gOutput;
// Per pixel: x = sum of resampling weights so far, y = the canonical's MIS weight so far, z = M so far, w = the
// canonical's target at the current neighbour (times the Jacobian).
layout(set = 0, binding = 2, std430) buffer State { vec4 s[]; } gState;
layout(set = 0, binding = 3) uniform sampler2D gPosW;
// [0] neighbour shifts tried, [1] of them failed, [2] [3] collisions (64-bit), [4 + b] replays cut (limits.glsl),
// [4 + kCutCount] neighbour shifts that reconnect, [5 + kCutCount] of them failed, then from 6 + kCutCount the
// outcomes of the neighbours' samples shifted here (GHOST_COUNT_SHIFT, kShiftStatsWords words) and after them those
// of the canonical sample shifted to the neighbours (the MIS weights' inverse shifts).
// Then the cost of the shifts from kReuseCost (GHOST_COUNT_SHIFT_COST: shifts traced, the segments they traced, lanes).
layout(set = 0, binding = 4, std430) buffer Stats { uint counters[]; } gStats;
// Per pixel between dispatches (pc.expected): xyz = the neighbours' weighted contributions so far.
layout(set = 0, binding = 5, std430) buffer EstimateSum { vec4 s[]; } gEstimateSum;
layout(set = 0, binding = 6, rgba32f) uniform writeonly image2D gEstimate;
// pairing: shared. Per pixel and slot (two, alternating by neighbour): the pixel's own sample shifted to its partner
// (ghost/SpatialReuse.glsl storeShiftRecord: three vec4).
layout(set = 0, binding = 7, std430) buffer Shifts { vec4 s[]; } gShifts;
layout(push_constant) uniform Push {
    uvec2 size;
    uint frame;
    uint seed;
    uint neighbours;  // k
    float radius;     // pixels
    uint round;
    uint phase;       // independent: 0 .. 2k - 1 neighbour phase / 2 (even: canonical there, odd: its sample here),
                      // 2k final; shared: neighbour j = 0 .. k - 1 (Spatial.comp: the own sample to partner j;
                      // SpatialFinal.comp: its combination, k - 1 with the final step)
    uint defensive;   // 1: defensive pairwise MIS (restir/ResamplingMis.glsl), 0: pairwise
    uint retraceSuffix;  // 1: trace every path past x_k again (suffix: retrace)
    float neighbourConfidence;  // K > 0: a neighbour's confidence M_j counts as M_j K / (M_j + K); 0: as M_j
    uint expected;    // 1: write gEstimate (the host's estimate: expected) in the last round
    uint lastRound;   // 1: this round's output is the pass's
    uint pairing;     // 1: shared (neighbours are partners; each pair's shifts traced once), 0: independent
    uint tileBits;    // shared: the matchings pair the cells of tiles of side 2^tileBits
    float colourVariance;  // rho > 0 (defensive, expected): the pixel's estimate weighs the canonical by the
                           // variance of a path's colour relative to its luminance's (ghost/SpatialFinal.comp);
                           // 0: as the resampling does
} pc;

// No surface under the pixel and no medium on its camera ray (the G-buffer's test, gbuffer.glsl): its own sample is
// the environment's exact value, nothing to reuse.
bool isBackground(uvec2 pixel) { return gbufferIsBackground(texelFetch(gPosW, ivec2(pixel), 0).w); }

#endif
