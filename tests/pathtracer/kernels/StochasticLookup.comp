#version 460
// StochasticLookup: the PathTracer's stochastic density lookup (GHOST_STOCHASTIC_LOOKUP, volume/Volume.glsl) at
// fixed world points, for TrackingTest.cpp. Per point, `draws` lookups through one DensityLookup from gLookupRng =
// rngSegment(rngCreate((i, 0), 0, 0, 0, seed), 0xfffffff1):
//   out[0]  the deterministic trilinear sigma_t (volumeSigmaT)
//   out[1]  mean of the stochastic draws, out[2] their mean square
//   out[3]  smallest draw, out[4] largest draw
//   out[5]  smallest of the 8 surrounding voxels' sigma_t, out[6] largest
//   With GHOST_TEST_SWITCH_GRIDS the grid buffers are read through the switch fallback (volume/NanoVDB.glsl) even
//   where the device indexes buffer arrays: the two must give the same bits.
#define GHOST_STOCHASTIC_LOOKUP
#ifdef GHOST_TEST_SWITCH_GRIDS
#undef GHOST_DYNAMIC_BUFFER_INDEXING
#endif
#include "volume/Volume.glsl"

layout(local_size_x = 64) in;
layout(set = 0, binding = 0, std430) readonly buffer Points { vec4 points[]; } gPoints;
layout(set = 0, binding = 1, std430) writeonly buffer Out { float values[]; } gOut;
layout(push_constant) uniform Push { uint count; uint seed; uint draws; } pc;

const uint kStride = 8u;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= pc.count) return;
    vec3 x = gPoints.points[i].xyz;
    SceneVolume vol = sceneVolume(0u);
    gLookupRng = rngSegment(rngCreate(uvec2(i, 0u), 0u, 0u, 0u, pc.seed), 0xfffffff1u);
    DensityLookup l = densityLookup(vol);
    float sum = 0.0, sumSq = 0.0, lo = 1e30, hi = -1e30;
    for (uint k = 0u; k < pc.draws; ++k) {
        float s = densityLookupSigmaT(l, x);
        sum += s, sumSq += s * s, lo = min(lo, s), hi = max(hi, s);
    }
    NanoAccessor a = nanoAccessor(vol.densityGrid);
    vec3 base = floor(volumeWorldToIndex(vol, x));
    float cLo = 1e30, cHi = -1e30;
    for (int c = 0; c < 8; ++c) {
        float v = vol.params.densityScale * nanoValue(a, ivec3(base) + ivec3(c & 1, (c >> 1) & 1, c >> 2));
        cLo = min(cLo, v), cHi = max(cHi, v);
    }
    float n = float(max(pc.draws, 1u));
    uint o = i * kStride;
    gOut.values[o + 0u] = volumeSigmaT(vol, x);
    gOut.values[o + 1u] = sum / n;
    gOut.values[o + 2u] = sumSq / n;
    gOut.values[o + 3u] = lo;
    gOut.values[o + 4u] = hi;
    gOut.values[o + 5u] = cLo;
    gOut.values[o + 6u] = cHi;
    gOut.values[o + 7u] = 0.0;
}
