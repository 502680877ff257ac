// DensityPyramid: reading the Baseline's coarse density grids (framework/scene/DensityPyramid.h, layout in
// DensityPyramidLayout.h): level k of volume v in one of three copies, the current density, its conservative copy
// (zero voxels next to density filled; what T* and distance sampling read), and the previous rendered frame's
// density (temporal MIS). A level is a grid of voxels with centres at integer level coordinates u; outside its
// box every value is 0. Level 0 may be kept in the scene's NanoVDB grid only (static volumes that did not fit):
// then lookups read NanoVDB, and conservative ones fill a zero voxel from its 27 neighbours on the fly.
//
//   PyramidGrid g = pyramidGrid(v, 1u, kPyramidConservative);
//   float sigma_t = g.densityScale * pyramidNearest(g, pyramidWorldToLevel(g, x));
//
// The host binds gDensityPyramid* with DensityPyramid::bind (descriptor set 2). Include this (or
// volume/ApproxTransmittance.glsl) before anything that includes volume/RegularTracking.glsl: the regular walk
// reads pyramid levels only when it sees this header first.
#ifndef GHOST_DENSITY_PYRAMID_GLSL
#define GHOST_DENSITY_PYRAMID_GLSL

#ifdef GHOST_REGULAR_TRACKING_GLSL
#error "include volume/DensityPyramid.glsl (or volume/ApproxTransmittance.glsl) before volume/RegularTracking.glsl"
#endif

#include "volume/Volume.glsl"

const uint kPyramidDensity = 0u, kPyramidConservative = 1u, kPyramidPreviousDensity = 2u;
const uint kPyramidHeaderWords = 4u, kPyramidLevelWords = 12u;

// Table then density levels; conservative levels; the previous frame's table and density levels.
layout(set = 2, binding = 0, std430) readonly buffer DensityPyramidBuffer { uint words[]; } gDensityPyramid;
layout(set = 2, binding = 1, std430) readonly buffer DensityPyramidConservativeBuffer { uint words[]; } gDensityPyramidConservative;
layout(set = 2, binding = 2, std430) readonly buffer DensityPyramidPreviousBuffer { uint words[]; } gDensityPyramidPrevious;

uint pyramidWord(uint copy, uint i) {
    switch (copy) {
        case kPyramidDensity: return gDensityPyramid.words[i];
        case kPyramidConservative: return gDensityPyramidConservative.words[i];
        default: return gDensityPyramidPrevious.words[i];
    }
}

// The table of a copy: the previous copy has its own (its frame's sizes), the conservative one shares the current.
uint pyramidTableWord(uint copy, uint i) { return pyramidWord(copy == kPyramidPreviousDensity ? copy : kPyramidDensity, i); }

struct PyramidGrid {
    uint copy;
    bool dense;         // false: level 0 read through the NanoVDB grid
    bool empty;         // no density (every value 0)
    uint offset;        // first word of the level in its buffer
    ivec3 dims;
    vec3 origin, scale; // index = origin + u * scale
    float voxelWorld;   // mean world length of a voxel's edges
    float densityScale; // sigma_t = densityScale * value
    mat4 worldToIndex;
    NanoAccessor acc;
};

// Level `level` of volume v (clamped to the volume's last level) in copy `copy`.
PyramidGrid pyramidGrid(uint v, uint level, uint copy) {
    PyramidGrid g;
    g.copy = copy;
    uint base = kPyramidHeaderWords + v * pyramidTableWord(copy, 1u);
    [[unroll]] for (int c = 0; c < 4; ++c)
        [[unroll]] for (int r = 0; r < 4; ++r) g.worldToIndex[c][r] = uintBitsToFloat(pyramidTableWord(copy, base + uint(4 * c + r)));
    uint levelCount = pyramidTableWord(copy, base + 16u), denseFrom = pyramidTableWord(copy, base + 17u);
    g.empty = levelCount == 0u;
    uint k = min(level, max(levelCount, 1u) - 1u);
    uint e = base + 20u + k * kPyramidLevelWords;
    g.dense = k >= denseFrom;
    g.origin = vec3(uintBitsToFloat(pyramidTableWord(copy, e)), uintBitsToFloat(pyramidTableWord(copy, e + 1u)),
                    uintBitsToFloat(pyramidTableWord(copy, e + 2u)));
    g.offset = pyramidTableWord(copy, copy == kPyramidConservative ? e + 7u : e + 3u);
    g.scale = vec3(uintBitsToFloat(pyramidTableWord(copy, e + 4u)), uintBitsToFloat(pyramidTableWord(copy, e + 5u)),
                   uintBitsToFloat(pyramidTableWord(copy, e + 6u)));
    g.dims = g.empty ? ivec3(0) : ivec3(pyramidTableWord(copy, e + 8u), pyramidTableWord(copy, e + 9u), pyramidTableWord(copy, e + 10u));
    g.voxelWorld = uintBitsToFloat(pyramidTableWord(copy, e + 11u));
    SceneVolume vol = sceneVolume(v);
    g.densityScale = vol.params.densityScale;
    if (!g.dense) g.acc = nanoAccessor(vol.densityGrid);
    return g;
}

// Level-0 grid value at level-0 cell c (relative to the box), negative as 0; 0 outside the box.
float pyramidNanoValue(inout PyramidGrid g, ivec3 c) {
    if (any(lessThan(c, ivec3(0))) || any(greaterThanEqual(c, g.dims))) return 0.0;
    return max(nanoValue(g.acc, ivec3(g.origin) + c), 0.0);
}

// A dense level (every level but a level 0 kept in NanoVDB) reads its 8 values without the loop: each is a bounds
// check and one load, so the inlined code stays small, and a march's step costs lavapipe's loop limiter 1
// iteration instead of 9 (the Baseline's multiple-scattering paths walk many marches in one kernel loop).
float pyramidDenseValue(PyramidGrid g, ivec3 c) {
    if (any(lessThan(c, ivec3(0))) || any(greaterThanEqual(c, g.dims))) return 0.0;
    return uintBitsToFloat(pyramidWord(g.copy, g.offset + uint(c.x + g.dims.x * (c.y + g.dims.y * c.z))));
}

// The value of voxel c of the level (0 outside its box).
float pyramidValue(inout PyramidGrid g, ivec3 c) {
    if (any(lessThan(c, ivec3(0))) || any(greaterThanEqual(c, g.dims))) return 0.0;
    if (g.dense) return pyramidDenseValue(g, c);
    // Level 0 in NanoVDB: the voxel (n = -1), then, for a zero voxel of the conservative copy, its 3x3x3
    // neighbourhood in DensityPyramidBase.comp's order (3x3 slabs at z - 1, z, z + 1, each y outer, x inner),
    // sum / 27. One lookup site in a loop keeps the inlined code small; lavapipe counts these iterations against
    // the caller's top-level loop, so long walks on this copy may stop early, and then report it.
    precise float sum = 0.0, column = 0.0;
    [[dont_unroll]] for (int n = -1; n < 27; ++n) {
        int j = n % 9;
        float d = pyramidNanoValue(g, n < 0 ? c : c + ivec3(j % 3, j / 3, n / 9) - 1);
        if (n < 0) {
            if (d != 0.0 || g.copy != kPyramidConservative) return d;
            continue;
        }
        column += d;
        if (j == 8) sum += column, column = 0.0;
    }
    return sum * (1.0 / 27.0);
}

// Level coordinates of a world position (voxel centres at integers).
vec3 pyramidWorldToLevel(PyramidGrid g, vec3 worldPos) { return ((g.worldToIndex * vec4(worldPos, 1.0)).xyz - g.origin) / g.scale; }

float pyramidNearest(inout PyramidGrid g, vec3 u) { return pyramidValue(g, ivec3(floor(u + 0.5))); }

// Trilinear between the 8 voxel centres around u, weighted as nanoSampleTrilinear (x, then y, then z). On level 0
// in NanoVDB one lookup site in a loop keeps the inlined code small (lavapipe then counts 8 iterations per call:
// see kMaxMarchSteps).
float pyramidTrilinear(inout PyramidGrid g, vec3 u) {
    vec3 b = floor(u), f = u - b;
    ivec3 i = ivec3(b);
    float v[8];
    if (g.dense) {
        v[0] = pyramidDenseValue(g, i), v[1] = pyramidDenseValue(g, i + ivec3(1, 0, 0));
        v[2] = pyramidDenseValue(g, i + ivec3(0, 1, 0)), v[3] = pyramidDenseValue(g, i + ivec3(1, 1, 0));
        v[4] = pyramidDenseValue(g, i + ivec3(0, 0, 1)), v[5] = pyramidDenseValue(g, i + ivec3(1, 0, 1));
        v[6] = pyramidDenseValue(g, i + ivec3(0, 1, 1)), v[7] = pyramidDenseValue(g, i + ivec3(1, 1, 1));
    } else {
        [[dont_unroll]] for (int c = 0; c < 8; ++c) v[c] = pyramidValue(g, i + ivec3(c & 1, (c >> 1) & 1, c >> 2));
    }
    float c00 = v[0] * (1.0 - f.x) + v[1] * f.x, c10 = v[2] * (1.0 - f.x) + v[3] * f.x;
    float c01 = v[4] * (1.0 - f.x) + v[5] * f.x, c11 = v[6] * (1.0 - f.x) + v[7] * f.x;
    return (c00 * (1.0 - f.y) + c10 * f.y) * (1.0 - f.z) + (c01 * (1.0 - f.y) + c11 * f.y) * f.z;
}

// sigma_t of volume v at a world position from one level and copy (trilinear or nearest): the density a Baseline
// vertex uses is pyramidSigmaT(v, x, 0u, kPyramidDensity, true), or kPyramidPreviousDensity for last frame's.
float pyramidSigmaT(uint v, vec3 worldPos, uint level, uint copy, bool trilinear) {
    PyramidGrid g = pyramidGrid(v, level, copy);
    vec3 u = pyramidWorldToLevel(g, worldPos);
    return g.densityScale * (trilinear ? pyramidTrilinear(g, u) : pyramidNearest(g, u));
}

#endif
