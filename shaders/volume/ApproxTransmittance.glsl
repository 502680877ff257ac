// ApproxTransmittance: the transmittances of Lin et al. 2021's Baseline (docs/algorithms.md section 3,
// docs/baseline-notes.md), read from the density pyramid (volume/DensityPyramid.glsl, bound by DensityPyramid::bind):
//   T*  approxTStar          regular tracking on a level, nearest lookup (candidates: conservative level 1)
//       approxSampleDistances up to 4 free-flight distances from one traversal, pdf sigma_t*(t) T*(t)
//   T~  approxTTilde         ray marching on a level at a fixed step, trilinear, deterministic midpoints
//                            (reuse: level 1, 1 voxel; candidate NEE: level 2, 1.5 voxels)
//   T   regularTransmittanceOf(regularSource(v, 0u, kPyramidDensity, true), ...)  (volume/RegularTracking.glsl):
//       the exact transmittance of the full-resolution trilinear density (final shading)
// and their products over every volume of the scene (sceneTStar, sceneTTilde, sceneT). Every walk is bounded; a
// walk that stops before the ray's end adds 1 to the caller's `truncations` (count them, never hide them).
#ifndef GHOST_APPROX_TRANSMITTANCE_GLSL
#define GHOST_APPROX_TRANSMITTANCE_GLSL

#include "volume/DensityPyramid.glsl"
#include "volume/RegularTracking.glsl"

// Steps one ray march may take: each step's trilinear lookup loops over 8 corners, and lavapipe ends a top-level
// loop after 65535 iterations of everything nested in it (a march cut short either way reports it).
const uint kMaxMarchSteps = 1u << 12;
const uint kMaxDistanceSamples = 4u;

// T*: regular tracking (exp(-sum sigma_t* dt), nearest) of volume v on `level` of `copy`.
float approxTStar(uint v, Ray ray, uint level, uint copy, inout uint truncations) {
    uint steps;
    bool truncated;
    float T = regularTransmittanceOf(regularSource(v, level, copy, false), ray, steps, truncated);
    truncations += truncated ? 1u : 0u;
    return T;
}

// Distances along a ray with pdf sigma_t*(t) T*(t) on one level (nearest): sample s hit at t[s] < ray.tMax with
// density pdf[s], or passed the ray's end (bit s of `escaped`: t = ray.tMax, pdf = T*(tMax), its probability).
// T[s] = T*(t[s]) either way. `truncated`: the walk stopped early (the unfinished samples count as escaped).
struct DistanceSamples {
    vec4 t, pdf, T;
    uint count, escaped;
    bool truncated;
};

// The collision distances for optical depths tau[0 .. count) (count <= 4) from one traversal: each sample is where
// the summed optical depth reaches its tau (inversion of T* against one exponential draw per sample).
DistanceSamples approxDistancesForTau(uint v, Ray ray, uint level, uint copy, vec4 tau, uint count) {
    DistanceSamples d;
    d.t = vec4(ray.tMax), d.pdf = vec4(0.0), d.T = vec4(1.0), d.count = min(count, kMaxDistanceSamples);
    d.escaped = (1u << d.count) - 1u, d.truncated = false;
    RegularWalk w;
    float sum = 0.0;
    if (regularWalkBegin(regularSource(v, level, copy, false), ray, w)) {
        float t0, t1, sigma_t;
        for (uint i = 0u; d.escaped != 0u && i < kMaxRegularSteps && regularNextVoxel(w, t0, t1, sigma_t); ++i) {
            float dtau = sigma_t * (t1 - t0);
            [[unroll]] for (uint s = 0u; s < kMaxDistanceSamples; ++s) {
                if ((d.escaped & (1u << s)) == 0u || !(sum + dtau > tau[s])) continue;
                // Sample s collides in this voxel.
                d.t[s] = clamp(t0 + (tau[s] - sum) / sigma_t, t0, t1);
                d.T[s] = exp(-tau[s]);
                d.pdf[s] = sigma_t * d.T[s];
                d.escaped &= ~(1u << s);
            }
            sum += dtau;
        }
        d.truncated = d.escaped != 0u && !regularWalkDone(w);
    }
    [[unroll]] for (uint s = 0u; s < kMaxDistanceSamples; ++s)
        if ((d.escaped & (1u << s)) != 0u) d.T[s] = exp(-sum), d.pdf[s] = d.T[s];
    return d;
}

// The same with tau drawn from rng: one -log(1 - u) per sample, the samples independent (as the release's 4).
DistanceSamples approxSampleDistances(uint v, Ray ray, uint level, uint copy, uint count, inout Rng rng) {
    vec4 tau = vec4(0.0);
    for (uint s = 0u; s < min(count, kMaxDistanceSamples); ++s) tau[s] = -log(1.0 - rngNext(rng));
    return approxDistancesForTau(v, ray, level, copy, tau, count);
}

// T~: ray marching through volume v on `level` of `copy` at a fixed step of `stepVoxels` (> 0) voxels of that level
// (world length stepVoxels * voxelWorld), the trilinear density at each step's midpoint. The steps start where the
// ray enters the level's box (or at ray.tMin inside it); the last one ends at the ray's end.
float approxTTilde(uint v, Ray ray, uint level, uint copy, float stepVoxels, inout uint truncations) {
    PyramidGrid g = pyramidGrid(v, level, copy);
    if (g.empty) return 1.0;
    // The box where trilinear lookups can be non-zero, in level coordinates.
    vec3 q = ((g.worldToIndex * vec4(ray.o, 1.0)).xyz - g.origin) / g.scale;
    vec3 dq = mat3(g.worldToIndex) * ray.d / g.scale;
    float t0, t1;
    if (!rayClipBox(makeRay(q, dq, ray.tMin, ray.tMax), vec3(-1.0), vec3(g.dims), t0, t1)) return 1.0;
    float dt = stepVoxels * g.voxelWorld / length(ray.d);
    if (!(dt > 0.0)) {  // a step of 0 voxels (a caller's bad property) never ends: count it, return no extinction
        truncations++;
        return 1.0;
    }
    float n = ceil((t1 - t0) / dt);
    uint steps = uint(min(n, float(kMaxMarchSteps)));
    float sum = 0.0;
    uint i = 0u;
    for (; i < steps; ++i) {
        float a = t0 + float(i) * dt, b = min(a + dt, t1);
        sum += pyramidTrilinear(g, q + (0.5 * (a + b)) * dq) * (b - a);
    }
    truncations += float(i) < n ? 1u : 0u;
    return exp(-g.densityScale * sum);
}

// Products over the scene's volumes (gScene.volumeCount, dynamically uniform).
float sceneTStar(Ray ray, uint level, uint copy, inout uint truncations) {
    float T = 1.0;
    for (uint v = 0u; v < gScene.volumeCount; ++v) T *= approxTStar(v, ray, level, copy, truncations);
    return T;
}

float sceneTTilde(Ray ray, uint level, uint copy, float stepVoxels, inout uint truncations) {
    float T = 1.0;
    for (uint v = 0u; v < gScene.volumeCount; ++v) T *= approxTTilde(v, ray, level, copy, stepVoxels, truncations);
    return T;
}

// T: the exact transmittance of the full-resolution trilinear density (current, or the previous frame's copy).
float sceneT(Ray ray, uint copy, inout uint truncations) {
    float T = 1.0;
    for (uint v = 0u; v < gScene.volumeCount; ++v) {
        uint steps;
        bool truncated;
        T *= regularTransmittanceOf(regularSource(v, 0u, copy, true), ray, steps, truncated);
        truncations += truncated ? 1u : 0u;
    }
    return T;
}

#endif
