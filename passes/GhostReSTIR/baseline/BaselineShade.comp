#version 460
// GhostReSTIR-Shade kernel, method baseline (Lin et al. 2021, FinalShading.cs.slang): the pixel estimate F(Y) * W
// with F evaluated in the pixel's domain with the exact transmittance T (full-resolution trilinear density, regular
// tracking integrated exactly per cell) on the camera ray and the shadow ray, W = wSum / (p_hat M) from the
// reservoir (p_hat with T~). This is what makes the Baseline unbiased without reuse: the approximate
// transmittances only steer the resampling. Debug images as the Ghost method's: M, W, the path length, and whether
// the last shift into the pixel failed. A non-finite estimate is dropped and counted.
#include "restir/BaselineTarget.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 1, rgba32f) uniform writeonly image2D gColor;
layout(set = 0, binding = 2, rgba32f) uniform writeonly image2D gDebugM;
layout(set = 0, binding = 3, rgba32f) uniform writeonly image2D gDebugW;
layout(set = 0, binding = 4, rgba32f) uniform writeonly image2D gDebugPathLength;
layout(set = 0, binding = 5, rgba32f) uniform writeonly image2D gDebugShiftFailed;
layout(set = 0, binding = 7, rgba32f) uniform writeonly image2D gDebugReconnection;  // 0: the Baseline never reconnects
// [0] non-finite estimates, [1] walks truncated, [2 + b] pixels with a cut of limits.glsl reason bit b.
layout(set = 0, binding = 6, std430) buffer Stats { uint counters[2 + kCutCount]; } gStats;
layout(push_constant) uniform Push {
    uvec2 size;
    uint frame;
    uint seed;
    uint maxBounces;  // the reservoirs' B (their stride)
} pc;
BASELINE_RESERVOIRS(0, Reservoirs, gReservoirs, pc.maxBounces)
uvec3 baselineBounceWords(uint source, uint index, uint j) { return gReservoirsBounceWords(index, j); }

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (any(greaterThanEqual(p, pc.size))) return;
    uint index = p.y * pc.size.x + p.x;
    BaselineReservoir r = gReservoirsLoad(index);
    uint truncations = 0u;
    float W = baselineW(r);
    vec3 L = vec3(0.0);
    if (W > 0.0) {
        Ray cam = baselineCameraRay(p, pc.size, pc.frame, pc.seed, false);
        L = baselineContribution(r, uvec2(0u, index), cam, baselineTExact(kPyramidDensity), truncations) * W;
    }
    if (!isFiniteVec(L)) {
        L = vec3(0.0);
        atomicAdd(gStats.counters[0], 1u);
    }
    ivec2 q = ivec2(p);
    imageStore(gColor, q, vec4(L, 1.0));
    imageStore(gDebugM, q, vec4(vec3(r.M), 1.0));
    imageStore(gDebugW, q, vec4(vec3(W), 1.0));
    imageStore(gDebugPathLength, q, vec4(vec3(baselineValid(r) ? float(baselinePathLength(r)) : 0.0), 1.0));
    imageStore(gDebugReconnection, q, vec4(0.0, 0.0, 0.0, 1.0));
    imageStore(gDebugShiftFailed, q, vec4(vec3((r.flags & kBaselineShiftFailed) != 0u ? 1.0 : 0.0), 1.0));
    if (truncations > 0u) atomicAdd(gStats.counters[1], truncations);
    GHOST_COUNT_CUTS(gStats.counters, 2u);
}
