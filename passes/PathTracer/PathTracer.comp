#version 460
// PathTracer kernel: the Null-Scattering reference, a thin kernel over the shared path sampler
// (shaders/path/NullScatteringPath.glsl) that sums the contribution of every event of a path. One thread per
// pixel; each dispatch traces pc.paths paths of the pixel (path indices pc.sampleIndex .. + pc.paths - 1 of the
// frame's pc.spp; the host dispatches until spp are done), and the first dispatch of a frame writes sum / spp,
// the others add theirs, so the sums run in path order whatever the split.
//
// The paths of one thread run in one loop over segments, which starts the thread's next path as soon as one ends
// (path regeneration): lavapipe runs 8 invocations in one SIMD register, so a loop over whole paths would keep a
// group of them as long as its longest path each time; over segments a thread whose path ended early goes on with
// its next one while the others finish theirs. The split in dispatches exists because lavapipe (gallivm) silently
// ends a top-level loop after 65535 iterations of everything nested in it (limits.glsl): the host keeps pc.paths
// small (PathTracer `pathsPerThread`), and every segment checks the limiter, so a cut is counted, never silent.
// Non-finite path contributions are dropped and counted in gStats, and so is every path a safety limit or the
// driver cut short.
#include "path/NullScatteringPath.glsl"
#ifdef GHOST_LANE_STATS
#extension GL_KHR_shader_subgroup_arithmetic : require
#endif

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba32f) uniform image2D gOutput;
// [0] discarded (non-finite) paths, [1] majorant violations, [2] paths traced, [3], [4] tentative collisions (low
// and high 32 bits; flights and shadow rays), [5 + b] paths cut by limits.glsl reason bit b, then with
// GHOST_LANE_STATS (benchmarks) lane work and group work, 64 bits each (PathTracer.h Stats::laneWork).
layout(set = 0, binding = 1, std430) buffer Stats { uint counters[9 + kCutCount]; } gStats;
layout(push_constant) uniform Push {
    uvec2 size;
    uint frame;
    uint seed;
    uint spp;
    uint sampleIndex;  // this dispatch's first path index in [0, spp)
    uint paths;        // paths per thread in this dispatch (>= 1)
    uint maxBounces;
    uint misMode;      // kMisNee, kMisPhase, kMisBoth
    uint regular;      // 1: regular tracking (voxel DDA, nearest density) instead of delta / ratio tracking
} pc;

vec3 gL = vec3(0.0);

bool onPathEvent(PathEvent e) {
    gL += e.F;
    return true;
}

// The streams of path `index` of this pixel and frame. `pixelSeed` seeds the pixel's low-discrepancy sequences.
Rng pathOf(uvec2 p, uint index, uint pixelSeed) {
    Rng path = pathStreamSalted(p, pc.frame, index, pc.seed, kSaltPathTracer);
#ifdef GHOST_QMC_SAMPLER
    // sampler: sobol: the pixel's samples (frame * spp + path index) spread over its sequences (qmc.glsl).
    path = rngWithQmc(path, pixelSeed, pc.frame * pc.spp + index);
#endif
#ifdef GHOST_STOCHASTIC_LOOKUP
    gLookupRng = lookupStream(path);
#endif
    return path;
}

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (any(greaterThanEqual(p, pc.size))) return;
    PathParams params = pathParams(pc.maxBounces, pc.misMode, pc.regular != 0u, true);
    PathCounters counters = pathCountersInit();
    uint discarded = 0u, cuts[kCutCount];
    for (uint b = 0u; b < kCutCount; ++b) cuts[b] = 0u;
    vec3 sum = pc.sampleIndex > 0u ? imageLoad(gOutput, ivec2(p)).rgb : vec3(0.0);
    float invSpp = 1.0 / float(max(pc.spp, 1u));
#ifdef GHOST_LANE_STATS
    uint laneWork = 0u, groupWork = 0u;
#endif

    uint k = 0u, segment = 0u;
    uint pixelSeed = pcg4d(uvec4(p, pc.seed, 0x51534d43u)).x;  // the same for every path of the pixel
    Rng path = pathOf(p, pc.sampleIndex, pixelSeed);
    Ray ray = pathCameraRay(path, p, pc.size);
    PathState s = pathStateBegin(ray);
    // One iteration per segment of the thread's paths; the guard bounds each path's segments as the sampler's own
    // loop does (kCutSegments).
    for (uint it = 0u; it < pc.paths * kMaxPathSegments; ++it) {
#ifdef GHOST_LANE_STATS
        uint before = counters.collisions;
#endif
        bool more = pathSegment(s, ray, path, segment, params, counters);
        ++segment;
#ifdef GHOST_LANE_STATS
        // A subgroup runs this iteration's nested loops as long as its busiest active lane (lanes past their last
        // path idle): work = the segment's tentative collisions + 1.
        uint work = counters.collisions - before + 1u;
        laneWork += work;
        uint busiest = subgroupMax(work);
        if (subgroupElect()) groupWork += busiest * gl_SubgroupSize;
#endif
        if (more && segment < kMaxPathSegments) continue;
        if (more) noteCut(kCutSegments);
        // The path ended: add it (never NaN or Inf: drop it and count it), count its cuts, start the next one.
        if (isFiniteVec(gL)) sum += gL * invSpp;
        else ++discarded;
        for (uint b = 0u; b < kCutCount; ++b)
            if ((gWalkCuts & (1u << b)) != 0u) ++cuts[b];
        gWalkCuts = 0u;
        if (++k == pc.paths) break;
        gL = vec3(0.0);
        segment = 0u;
        path = pathOf(p, pc.sampleIndex + k, pixelSeed);
        ray = pathCameraRay(path, p, pc.size);
        s = pathStateBegin(ray);
    }
    if (k < pc.paths) {
        // The loop stopped early: the driver's loop limiter ended it (its guard cannot fire before every path's
        // own). The paths not finished are missing from the sum: count them.
        gWalkCuts |= kCutLoop;
        for (uint b = 0u; b < kCutCount; ++b)
            if ((gWalkCuts & (1u << b)) != 0u) cuts[b] += pc.paths - k;
    }
    imageStore(gOutput, ivec2(p), vec4(sum, 1.0));

    if (discarded > 0u) atomicAdd(gStats.counters[0], discarded);
    if (counters.violations > 0u) atomicAdd(gStats.counters[1], counters.violations);
    atomicAdd(gStats.counters[2], pc.paths);
    GHOST_ADD_COUNT64(gStats.counters, 3u, counters.collisions);
    for (uint b = 0u; b < kCutCount; ++b)
        if (cuts[b] > 0u) atomicAdd(gStats.counters[5u + b], cuts[b]);
#ifdef GHOST_LANE_STATS
    GHOST_ADD_COUNT64(gStats.counters, 5u + kCutCount, laneWork);
    GHOST_ADD_COUNT64(gStats.counters, 7u + kCutCount, groupWork);
#endif
}
