#version 460
// PathTracer kernel: the Null-Scattering reference, a thin kernel over the shared path sampler
// (shaders/path/NullScatteringPath.glsl) that sums the contribution of every event of a path. One thread per pixel
// and one path per dispatch: the host dispatches `spp` times (pc.sampleIndex), the first writes path / spp, the
// others add theirs. One path per invocation because lavapipe (gallivm) silently ends a top-level loop after 65535
// iterations of everything nested in it (limits.glsl): a per-pixel sample loop around the tracking loops would cut
// paths short and bias the mean. Non-finite path contributions are dropped and counted in gStats, and so is
// every path a safety limit or the driver cut short.
#include "path/NullScatteringPath.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba32f) uniform image2D gOutput;
// [0] discarded (non-finite) paths, [1] majorant violations, [2] paths traced, [3], [4] tentative collisions (low
// and high 32 bits; flights and shadow rays), [5 + b] paths cut by limits.glsl reason bit b.
layout(set = 0, binding = 1, std430) buffer Stats { uint counters[5 + kCutCount]; } gStats;
layout(push_constant) uniform Push {
    uvec2 size;
    uint frame;
    uint seed;
    uint spp;
    uint sampleIndex;  // this dispatch's path index in [0, spp)
    uint maxBounces;
    uint misMode;      // kMisNee, kMisPhase, kMisBoth
    uint regular;      // 1: regular tracking (voxel DDA, nearest density) instead of delta / ratio tracking
} pc;

vec3 gL = vec3(0.0);

bool onPathEvent(PathEvent e) {
    gL += e.F;
    return true;
}

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (any(greaterThanEqual(p, pc.size))) return;
    PathParams params = pathParams(pc.maxBounces, pc.misMode, pc.regular != 0u, true);
    PathCounters counters = PathCounters(0u, 0u);
    Rng path = pathStreamSalted(p, pc.frame, pc.sampleIndex, pc.seed, kSaltPathTracer);
#ifdef GHOST_QMC_SAMPLER
    // sampler: sobol: the pixel's samples (frame * spp + path index) spread over its sequences (qmc.glsl).
    path = rngWithQmc(path, pcg4d(uvec4(p, pc.seed, 0x51534d43u)).x, pc.frame * pc.spp + pc.sampleIndex);
#endif
#ifdef GHOST_STOCHASTIC_LOOKUP
    gLookupRng = lookupStream(path);
#endif
    traceNullScatteringPath(path, pathCameraRay(path, p, pc.size), params, counters);
    vec3 L = gL;
    // Never let NaN or Inf reach an accumulation buffer: drop the path and count it.
    if (!isFiniteVec(L)) {
        L = vec3(0.0);
        atomicAdd(gStats.counters[0], 1u);
    }
    if (counters.violations > 0u) atomicAdd(gStats.counters[1], counters.violations);
    atomicAdd(gStats.counters[2], 1u);
    GHOST_ADD_COUNT64(gStats.counters, 3u, counters.collisions);
    GHOST_COUNT_CUTS(gStats.counters, 5u);
    vec3 mean = L / float(max(pc.spp, 1u));
    if (pc.sampleIndex > 0u) mean += imageLoad(gOutput, ivec2(p)).rgb;
    imageStore(gOutput, ivec2(p), vec4(mean, 1.0));
}
