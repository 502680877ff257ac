// RegularTracking: the Baseline's way through a volume (ALGORITHMS.md section 1): a DDA over the density grid's
// voxels with a piecewise-constant density per voxel (nearest lookup: voxel c covers index space [c - 0.5,
// c + 0.5)), summing sigma_t dt exactly. Free-flight sampling inverts the summed optical depth against one
// exponential draw; transmittance is exp(-sum). Its cost grows with the number of voxels a ray crosses, which is
// one of the paper's points; the medium it sees is the nearest-lookup one, not the trilinear one delta tracking
// sees, so the two agree only where the density is smooth on the voxel scale.
#ifndef GHOST_REGULAR_TRACKING_GLSL
#define GHOST_REGULAR_TRACKING_GLSL

#include "volume/Tracking.glsl"

// Voxel steps one walk may take (a guard; kCutRegular when reached. lavapipe ends a top-level loop after 65535
// nested iterations, limits.glsl: keep walks short).
const uint kMaxRegularSteps = 1u << 14;

struct RegularWalk {
    NanoAccessor acc;
    ivec3 cell, step;
    vec3 q, dq;      // ray origin and direction in voxel-cell space (index + 0.5)
    vec3 tNext;      // t of the next cell crossing per axis
    float t, tEnd;
    float densityScale;
};

float regularNextCrossing(RegularWalk w, int a) {
    if (w.step[a] == 0) return kInf;
    return (float(w.cell[a] + (w.step[a] > 0 ? 1 : 0)) - w.q[a]) / w.dq[a];
}

// Starts a walk of volume v over the part of [ray.tMin, ray.tMax] inside its bounds; false when it misses.
bool regularWalkBegin(uint v, Ray ray, out RegularWalk w) {
    SceneVolume vol = sceneVolume(v);
    float t0, t1;
    w.t = 0.0, w.tEnd = 0.0;
    if (vol.densityGrid == kNoGrid || !volumeClipRay(vol, ray, t0, t1)) return false;
    w.acc = nanoAccessor(vol.densityGrid);
    Ray r = volumeRayToIndex(vol, ray);
    w.q = r.o + 0.5, w.dq = r.d;
    w.t = t0, w.tEnd = t1;
    w.densityScale = vol.params.densityScale;
    w.cell = ivec3(floor(w.q + t0 * w.dq));
    for (int a = 0; a < 3; ++a) w.step[a] = w.dq[a] > 0.0 ? 1 : (w.dq[a] < 0.0 ? -1 : 0);
    for (int a = 0; a < 3; ++a) w.tNext[a] = regularNextCrossing(w, a);
    return true;
}

// The next voxel piece [t0, t1] with its sigma_t; false past the end.
bool regularNextVoxel(inout RegularWalk w, out float t0, out float t1, out float sigma_t) {
    t0 = w.t, t1 = w.t, sigma_t = 0.0;
    if (!(w.t < w.tEnd)) return false;
    sigma_t = w.densityScale * max(nanoValue(w.acc, w.cell), 0.0);
    int a = w.tNext.x < w.tNext.y ? (w.tNext.x < w.tNext.z ? 0 : 2) : (w.tNext.y < w.tNext.z ? 1 : 2);
    t1 = max(min(w.tNext[a], w.tEnd), w.t);
    w.cell[a] += w.step[a];
    w.tNext[a] = regularNextCrossing(w, a);
    w.t = t1;
    return true;
}

// Regular-tracking free flight through volume v, with the same result as deltaTrack: one exponential draw
// (then one event draw at the collision). Emission is added at the collision as (sigma_a / sigma_t) Le (its
// expectation is the emission integral). r_l_scale = 1 / T of the flight when it escapes (the phase strategy's
// pdf of passing is T itself). `collisions` counts voxel steps.
DeltaTrackResult regularTrack(uint v, Ray ray, inout Rng rng) {
    DeltaTrackResult r = deltaTrackResultInit(ray.tMax);
    float tau = -log(1.0 - rngNext(rng)), sum = 0.0;
    RegularWalk w;
    if (!regularWalkBegin(v, ray, w)) return r;
    SceneVolume vol = sceneVolume(v);
    float t0, t1, sigma_t;
    uint i = 0u;
    for (; i < kMaxRegularSteps; ++i) {
        if (!regularNextVoxel(w, t0, t1, sigma_t)) {
            // Escaped: the phase strategy's pdf of passing is T = exp(-sum) itself.
            r.r_l_scale = exp(sum), r.P_null = exp(-sum);
            return r;
        }
        r.collisions++;
        float dtau = sigma_t * (t1 - t0);
        if (sum + dtau <= tau) {
            sum += dtau;
            continue;
        }
        // A real collision in this voxel.
        float t = t0 + (tau - sum) / sigma_t;
        vec3 albedo = vol.params.albedo;
        if ((vol.params.flags & (kVolumeHasEmission | kVolumeHasTemperature)) != 0u)
            r.emission = (1.0 - albedo) * volumeEmission(vol, ray.o + t * ray.d);
        float pScatter = (albedo.x + albedo.y + albedo.z) / 3.0;
        r.t = t;
        r.mu_bar = sigma_t;
        if (rngNext(rng) < pScatter) {
            r.event = kTrackScattered;
            r.scatterWeight = albedo / pScatter;
        } else {
            r.event = kTrackAbsorbed;
        }
        return r;
    }
    noteLoopCut(i, kMaxRegularSteps, kCutRegular);
    r.r_l_scale = exp(sum), r.P_null = exp(-sum);
    return r;
}

// Transmittance exp(-sum sigma_t dt) of volume v along the ray (regular tracking's shadow rays).
float regularTransmittance(uint v, Ray ray, out uint steps) {
    steps = 0u;
    RegularWalk w;
    if (!regularWalkBegin(v, ray, w)) return 1.0;
    float sum = 0.0, t0, t1, sigma_t;
    uint i = 0u;
    for (; i < kMaxRegularSteps; ++i) {
        if (!regularNextVoxel(w, t0, t1, sigma_t)) return exp(-sum);
        steps++;
        sum += sigma_t * (t1 - t0);
    }
    noteLoopCut(i, kMaxRegularSteps, kCutRegular);
    return exp(-sum);
}

#endif
