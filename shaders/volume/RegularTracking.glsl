// RegularTracking: the Baseline's way through a volume (docs/algorithms.md section 1): a DDA over the cells of a
// density grid, summing the optical depth of each cell piece exactly. Nearest lookup: voxel c covers index space
// [c - 0.5, c + 0.5) with a constant sigma_t, so a piece adds sigma_t dt. Trilinear: the dual cell c between the
// voxel centres c .. c + 1 holds the trilinear density, a cubic along the ray, whose integral Simpson's rule gives
// exactly; exp(-sum) is then the exact transmittance of the trilinear medium delta tracking sees (the Baseline's T,
// as the release's trilinear "analytic tracking" at mip 0). Free-flight sampling inverts the summed optical depth
// against one exponential draw (nearest only). The cost grows with the number of voxels a ray crosses, which is one
// of the paper's points; the nearest medium differs from the trilinear one where the density is not smooth on the
// voxel scale.
//
// What a walk reads is a RegularSource: without volume/DensityPyramid.glsl, level 0 of the volume's density (its
// NanoVDB grid, regularFullResolution); with that header included first, any level of any pyramid copy
// (regularSource: the Baseline's T* on a coarse conservative level goes through the same walk).
#ifndef GHOST_REGULAR_TRACKING_GLSL
#define GHOST_REGULAR_TRACKING_GLSL

#include "volume/Tracking.glsl"

// Cell steps one walk may take (a guard, kCutRegular when reached; lavapipe ends a top-level loop after 65535
// nested iterations, limits.glsl: keep walks short);
// a trilinear cell reads its 8 corners in a loop, so trilinear walks take fewer. A walk that stops before its end
// reports it (regularWalkDone is false), whoever stopped it.
const uint kMaxRegularSteps = 1u << 14, kMaxRegularTrilinearSteps = 1u << 12;

struct RegularSource {
    uint volume, level, copy;
    bool trilinear;  // dual cells with the trilinear density, else voxels with the nearest one
};

// Level 0 of volume v's current density.
RegularSource regularFullResolution(uint v, bool trilinear) {
    RegularSource s;
    s.volume = v, s.level = 0u, s.copy = 0u, s.trilinear = trilinear;
    return s;
}

#ifdef GHOST_DENSITY_PYRAMID_GLSL
// Level `level` of copy `copy` (kPyramidDensity, kPyramidConservative, kPyramidPreviousDensity) of volume v.
RegularSource regularSource(uint v, uint level, uint copy, bool trilinear) {
    RegularSource s;
    s.volume = v, s.level = level, s.copy = copy, s.trilinear = trilinear;
    return s;
}
#endif

struct RegularWalk {
#ifdef GHOST_DENSITY_PYRAMID_GLSL
    PyramidGrid grid;
#else
    NanoAccessor acc;
#endif
    bool trilinear;
    float densityScale;
    ivec3 cell, step;
    vec3 q, dq;      // ray origin and direction in cell space: cell c covers [c, c + 1)
    vec3 tNext;      // t of the next cell crossing per axis
    float t, tEnd;
};

float regularNextCrossing(RegularWalk w, int a) {
    if (w.step[a] == 0) return kInf;
    return (float(w.cell[a] + (w.step[a] > 0 ? 1 : 0)) - w.q[a]) / w.dq[a];
}

// Starts a walk through source s over the part of [ray.tMin, ray.tMax] where it can be non-zero; false when the
// ray misses it.
bool regularWalkBegin(RegularSource s, Ray ray, out RegularWalk w) {
    SceneVolume vol = sceneVolume(s.volume);
    float t0, t1;
    w.t = 0.0, w.tEnd = 0.0;
    w.trilinear = s.trilinear;
    vec3 shift = vec3(s.trilinear ? 0.0 : 0.5);
#ifdef GHOST_DENSITY_PYRAMID_GLSL
    // Cell space of the level; clip to its cells (voxels [0, dims), or dual cells [-1, dims)).
    w.grid = pyramidGrid(s.volume, s.level, s.copy);
    if (w.grid.empty) return false;
    w.q = ((w.grid.worldToIndex * vec4(ray.o, 1.0)).xyz - w.grid.origin) / w.grid.scale + shift;
    w.dq = mat3(w.grid.worldToIndex) * ray.d / w.grid.scale;
    w.densityScale = w.grid.densityScale;
    if (!rayClipBox(makeRay(w.q, w.dq, ray.tMin, ray.tMax), vec3(s.trilinear ? -1.0 : 0.0), vec3(w.grid.dims), t0, t1))
        return false;
#else
    if (vol.densityGrid == kNoGrid || !volumeClipRay(vol, ray, t0, t1)) return false;
    w.acc = nanoAccessor(vol.densityGrid);
    Ray r = volumeRayToIndex(vol, ray);
    w.q = r.o + shift, w.dq = r.d;
    w.densityScale = vol.params.densityScale;
#endif
    w.t = t0, w.tEnd = t1;
    w.cell = ivec3(floor(w.q + t0 * w.dq));
    for (int a = 0; a < 3; ++a) w.step[a] = w.dq[a] > 0.0 ? 1 : (w.dq[a] < 0.0 ? -1 : 0);
    for (int a = 0; a < 3; ++a) w.tNext[a] = regularNextCrossing(w, a);
    return true;
}

// Volume v's full-resolution density, nearest (the walk the PathTracer's regular mode takes).
bool regularWalkBegin(uint v, Ray ray, out RegularWalk w) { return regularWalkBegin(regularFullResolution(v, false), ray, w); }

bool regularWalkDone(RegularWalk w) { return !(w.t < w.tEnd); }

// The grid value of cell c (negative values as 0).
float regularCellValue(inout RegularWalk w, ivec3 c) {
#ifdef GHOST_DENSITY_PYRAMID_GLSL
    return pyramidValue(w.grid, c);
#else
    return max(nanoValue(w.acc, c), 0.0);
#endif
}

// The next cell and the piece [t0, t1] of the ray inside it; false past the end.
bool regularNextCell(inout RegularWalk w, out ivec3 cell, out float t0, out float t1) {
    cell = w.cell, t0 = w.t, t1 = w.t;
    if (regularWalkDone(w)) return false;
    int a = w.tNext.x < w.tNext.y ? (w.tNext.x < w.tNext.z ? 0 : 2) : (w.tNext.y < w.tNext.z ? 1 : 2);
    t1 = max(min(w.tNext[a], w.tEnd), w.t);
    w.cell[a] += w.step[a];
    w.tNext[a] = regularNextCrossing(w, a);
    w.t = t1;
    return true;
}

// The next voxel piece [t0, t1] with its sigma_t (nearest walks); false past the end.
bool regularNextVoxel(inout RegularWalk w, out float t0, out float t1, out float sigma_t) {
    ivec3 c;
    sigma_t = 0.0;
    if (!regularNextCell(w, c, t0, t1)) return false;
    sigma_t = w.densityScale * regularCellValue(w, c);
    return true;
}

float regularTrilinear(float v[8], vec3 f) {
    float c00 = v[0] * (1.0 - f.x) + v[1] * f.x, c10 = v[2] * (1.0 - f.x) + v[3] * f.x;
    float c01 = v[4] * (1.0 - f.x) + v[5] * f.x, c11 = v[6] * (1.0 - f.x) + v[7] * f.x;
    return (c00 * (1.0 - f.y) + c10 * f.y) * (1.0 - f.z) + (c01 * (1.0 - f.y) + c11 * f.y) * f.z;
}

// The next piece [t0, t1] with its optical depth tau (exact for either lookup); false past the end.
bool regularNextPiece(inout RegularWalk w, out float t0, out float t1, out float tau) {
    ivec3 c;
    tau = 0.0;
    if (!regularNextCell(w, c, t0, t1)) return false;
    if (!w.trilinear) {
        tau = w.densityScale * regularCellValue(w, c) * (t1 - t0);
        return true;
    }
    // Simpson's rule on the cubic the trilinear density is along the ray (one lookup site in a loop over the 8
    // corners keeps the inlined code small).
    float v[8];
    [[dont_unroll]] for (int k = 0; k < 8; ++k) v[k] = regularCellValue(w, c + ivec3(k & 1, (k >> 1) & 1, k >> 2));
    vec3 f0 = w.q + t0 * w.dq - vec3(c), f1 = w.q + t1 * w.dq - vec3(c);
    float s = regularTrilinear(v, f0) + 4.0 * regularTrilinear(v, 0.5 * (f0 + f1)) + regularTrilinear(v, f1);
    tau = w.densityScale * (t1 - t0) * s / 6.0;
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
            r.r_l_scale = exp(sum), r.P_null = exp(-sum), r.logP_null = -sum;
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
    r.r_l_scale = exp(sum), r.P_null = exp(-sum), r.logP_null = -sum;
    return r;
}

// Transmittance exp(-sum tau) of source s along the ray: regular tracking (nearest) or the exact transmittance of
// the trilinear density. `steps` counts cells; `truncated` is set when the walk stopped before the ray's end.
float regularTransmittanceOf(RegularSource s, Ray ray, out uint steps, out bool truncated) {
    steps = 0u, truncated = false;
    RegularWalk w;
    if (!regularWalkBegin(s, ray, w)) return 1.0;
    float sum = 0.0, t0, t1, tau;
    const uint maxSteps = s.trilinear ? kMaxRegularTrilinearSteps : kMaxRegularSteps;
    while (steps < maxSteps && regularNextPiece(w, t0, t1, tau)) {
        steps++;
        sum += tau;
    }
    truncated = !regularWalkDone(w);
    // The walk's own state tells a stop before the end (limits.glsl): the guard, or the driver's loop limit.
    if (truncated) noteCut(steps >= maxSteps ? kCutRegular : kCutLoop);
    return exp(-sum);
}

// Transmittance exp(-sum sigma_t dt) of volume v's full-resolution nearest density (regular tracking's shadow rays).
float regularTransmittance(uint v, Ray ray, out uint steps) {
    bool truncated;
    return regularTransmittanceOf(regularFullResolution(v, false), ray, steps, truncated);
}

#endif
