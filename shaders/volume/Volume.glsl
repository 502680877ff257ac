// Volume: the media of the scene in world space: extinction sigma_t = densityScale * density (trilinear),
// albedo, Henyey-Greenstein g, and emission Le (emission grid times emissionColor, or blackbody radiance of the
// temperature grid, times emissionScale; scenes/README.md). World positions go to each grid's index space through
// the volume's transform. Volume indices must be dynamically uniform (loop over gScene.volumeCount).
#ifndef GHOST_VOLUME_GLSL
#define GHOST_VOLUME_GLSL

#include "math.glsl"
#include "ray.glsl"
#include "rng.glsl"
#include "volume/NanoVDB.glsl"

SceneVolume sceneVolume(uint v) { return gSceneVolumes.volumes[v]; }

vec3 volumeWorldToIndex(SceneVolume vol, vec3 worldPos) { return (vol.params.worldToIndex * vec4(worldPos, 1.0)).xyz; }

// A ray in the density grid's index space with the same parameter t (the direction is not renormalized).
Ray volumeRayToIndex(SceneVolume vol, Ray ray) {
    Ray r = ray;
    r.o = (vol.params.worldToIndex * vec4(ray.o, 1.0)).xyz;
    r.d = mat3(vol.params.worldToIndex) * ray.d;
    return r;
}

// Grid value of the density grid at a world position (0 without a density grid).
float volumeDensity(SceneVolume vol, vec3 worldPos, bool trilinear) {
    if (vol.densityGrid == kNoGrid) return 0.0;
    NanoAccessor a = nanoAccessor(vol.densityGrid);
    vec3 p = volumeWorldToIndex(vol, worldPos);
    return trilinear ? nanoSampleTrilinear(a, p) : nanoSampleNearest(a, p);
}

// Extinction per world unit (trilinear density).
float volumeSigmaT(SceneVolume vol, vec3 worldPos) { return vol.params.densityScale * volumeDensity(vol, worldPos, true); }

// A density lookup site kept across the lookups of one walk: its NanoVDB read accessor remembers the last leaf and
// internal nodes, so the next tentative collision in the same leaf (8^3 voxels) or node skips the descent from the
// root. Only a cache: every lookup returns what volumeSigmaT would.
struct DensityLookup {
    SceneVolume vol;
    NanoAccessor acc;
};

DensityLookup densityLookup(SceneVolume vol) {
    DensityLookup l;
    l.vol = vol;
    l.acc = nanoAccessor(vol.densityGrid == kNoGrid ? 0u : vol.densityGrid);
    return l;
}

// With GHOST_STOCHASTIC_LOOKUP (the PathTracer's `lookup: stochastic`) a lookup reads one voxel drawn with its
// trilinear weight from gLookupRng, which the kernel sets (pathStreams.glsl lookupStream): an unbiased estimate of
// the trilinear sigma_t, bounded by the voxels' maximum. Delta and ratio tracking stay unbiased with it (their
// estimators are linear in sigma_t at each tentative collision, and the draw is independent of everything else).
// Kernels that replay paths (ReSTIR) must not define it: a path-wide stream would give a shift's lookups other
// draws as soon as one segment takes another number of tentative collisions. They define GHOST_REPLAYABLE_LOOKUP
// instead, and with GHOST_REPLAY_STOCHASTIC too (GhostReSTIR-Initial `lookup: stochastic`, and the reuse passes'
// kernels built for the samples it draws) every walk of a path (a segment's flight, its shadow ray) draws its
// lookups from a stream of its own, set by the path sampler (path/NullScatteringPath.glsl pathLookupWalk), tentative
// collision i at draw i of it, so a replay sees the same draws wherever it walks; forced-null walks place each lookup
// with densityLookupAt (volume/Tracking.glsl). The choice is the kernel's, not a flag read at run time: a device
// that runs every branch of a kernel under a mask (lavapipe) would pay for both lookups at each tentative collision.
#if defined(GHOST_STOCHASTIC_LOOKUP) || defined(GHOST_REPLAYABLE_LOOKUP)
Rng gLookupRng;
#endif
#ifdef GHOST_REPLAYABLE_LOOKUP
#ifdef GHOST_REPLAY_STOCHASTIC
const bool gLookupStochastic = true;
#else
const bool gLookupStochastic = false;
#endif
#endif

// The next lookup reads draw i of the walk's stream (GHOST_REPLAY_STOCHASTIC; elsewhere nothing to place).
void densityLookupAt(uint i) {
#if defined(GHOST_REPLAYABLE_LOOKUP) && defined(GHOST_REPLAY_STOCHASTIC)
    rngSkipTo(gLookupRng, i);
#endif
}

float densityLookupSigmaT(inout DensityLookup l, vec3 worldPos) {
    if (l.vol.densityGrid == kNoGrid) return 0.0;
    vec3 p = volumeWorldToIndex(l.vol, worldPos);
#ifdef GHOST_STOCHASTIC_LOOKUP
    return l.vol.params.densityScale * nanoSampleStochastic(l.acc, p, rngNextUint3(gLookupRng));
#else
#ifdef GHOST_REPLAYABLE_LOOKUP
    if (gLookupStochastic) return l.vol.params.densityScale * nanoSampleStochastic(l.acc, p, rngNextUint3(gLookupRng));
#endif
    return l.vol.params.densityScale * nanoSampleTrilinear(l.acc, p);
#endif
}

// Blackbody radiance from the scene's table (framework/scene/Blackbody.h), linear between entries, clamped.
vec3 blackbodyRadiance(float kelvin) {
    if (!(kelvin >= 400.0) || gScene.blackbodyCount < 2u) return vec3(0.0);
    float x = clamp(kelvin / gScene.blackbodyMaxKelvin, 0.0, 1.0) * float(gScene.blackbodyCount - 1u);
    uint i = min(uint(x), gScene.blackbodyCount - 2u);
    float f = x - float(i);
    return mix(gSceneBlackbody.entries[i].rgb, gSceneBlackbody.entries[i + 1u].rgb, f);
}

// Emitted radiance Le at a world position (trilinear grids). GHOST_SCENE_NO_MEDIUM_EMISSION (a kernel built for a
// scene whose volumes do not emit, SceneGpu.h sceneKernelDefines): zero, so the lookups drop out of every caller.
vec3 volumeEmission(SceneVolume vol, vec3 worldPos) {
#ifdef GHOST_SCENE_NO_MEDIUM_EMISSION
    return vec3(0.0);
#endif
    uint flags = vol.params.flags;
    if ((flags & (kVolumeHasEmission | kVolumeHasTemperature)) == 0u) return vec3(0.0);
    vec3 p = (vol.emissionWorldToIndex * vec4(worldPos, 1.0)).xyz;
    float e = 1.0;
    if (vol.emissionGrid != kNoGrid) {
        NanoAccessor a = nanoAccessor(vol.emissionGrid);
        e = nanoSampleTrilinear(a, p);
    }
    vec3 color = vol.params.emissionColor;
    if (vol.temperatureGrid != kNoGrid) {
        NanoAccessor a = nanoAccessor(vol.temperatureGrid);
        float kelvin = vol.params.temperatureOffset + vol.params.temperatureScale * nanoSampleTrilinear(a, p);
        color = blackbodyRadiance(kelvin);
    }
    return vol.params.emissionScale * e * color;
}

// The ray interval inside the volume's world bounds, clipped to [ray.tMin, ray.tMax]; false when it misses.
bool volumeClipRay(SceneVolume vol, Ray ray, out float t0, out float t1) {
    return rayClipBox(ray, vol.params.boundsMin, vol.params.boundsMax, t0, t1);
}

// True when the ray meets the world bounds of some volume of the scene.
bool rayMeetsVolumeBounds(Ray ray) {
    float t0, t1;
    for (uint v = 0u; v < gScene.volumeCount; ++v)
        if (volumeClipRay(sceneVolume(v), ray, t0, t1)) return true;
    return false;
}

#endif
