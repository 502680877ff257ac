// MajorantDDA: walks a volume's majorant grid (framework/scene/MajorantGrid.h) along a ray, cell by cell
// (Amanatides-Woo in the density grid's index space; t stays the world ray's parameter). docs/algorithms.md section 1:
// one exponential optical depth per tentative collision is marched across cells, never redrawn at boundaries:
//
//   MajorantDDA it = majorantDDABegin(v, ray);
//   float tau = -log(1.0 - rngNext(rng)), t, mu_bar;
//   while (majorantAdvance(it, tau, t, mu_bar)) { ...tentative collision at t...; tau = -log(1.0 - rngNext(rng)); }
//
// mu_bar = densityScale * cell maximum (extinction units). Outside the grid's domain the majorant is taken as 0
// (the grid's `outside`, the density background, is 0 for every density grid the loader accepts).
#ifndef GHOST_MAJORANT_DDA_GLSL
#define GHOST_MAJORANT_DDA_GLSL

#include "limits.glsl"
#include "volume/Volume.glsl"

// Cells one majorantAdvance may cross for one tentative collision (a guard; kCutMajorantWalk when reached).
const int kMaxMajorantSteps = 1 << 16;

struct MajorantDDA {
    uint base;          // word offset of the MajorantGridHeader in gSceneMajorants
    float densityScale;
    ivec3 dims;
    ivec3 cell;         // current cell
    ivec3 step;         // +1 / -1 per axis (0: the ray is parallel to that axis)
    vec3 localOrigin;   // ray origin and direction in cell units (index space / brickSize, from the grid origin)
    vec3 localDir;
    vec3 tNext;         // t where the ray leaves the current cell along each axis
    float t;            // current position along the ray
    float tEnd;         // min(ray.tMax, where the ray leaves the grid)
    bool running;       // false once the walk has passed tEnd or left the grid
};

float majorantCell(uint base, ivec3 dims, ivec3 c) {
    return uintBitsToFloat(gSceneMajorants.words[base + 8u + uint(c.x + dims.x * (c.y + dims.y * c.z))]);
}

// Volume v's occupancy bits (MajorantGrid.h): where the trilinear density can be non-zero, one bit per dual cell of
// the majorant's domain, in rows along x. The volume must have them (params.occupancyOffset != kVolumeNoOccupancy).
struct MajorantOccupancy {
    uint words;        // word offset of the bits in gSceneMajorants
    uint wordsPerRow;
    ivec3 origin, size;  // the domain's first dual cell and its size in dual cells (brickSize * dims)
};

MajorantOccupancy majorantOccupancy(SceneVolume vol) {
    uint base = vol.majorantOffset;
    MajorantOccupancy o;
    o.words = vol.params.occupancyOffset;
    o.origin = ivec3(gSceneMajorants.words[base], gSceneMajorants.words[base + 1u], gSceneMajorants.words[base + 2u]);
    int brick = int(gSceneMajorants.words[base + 3u]);
    o.size = brick * ivec3(gSceneMajorants.words[base + 4u], gSceneMajorants.words[base + 5u], gSceneMajorants.words[base + 6u]);
    o.wordsPerRow = uint(o.size.x + 31) / 32u;
    return o;
}

// Whether dual cell d (index space: the cell between voxel centres d .. d + 1) has a voxel above 0 among its 8
// corners. False outside the majorant's domain, where the density is 0.
bool majorantDualCellOccupied(MajorantOccupancy o, ivec3 d) {
    ivec3 l = d - o.origin;
    if (any(lessThan(l, ivec3(0))) || any(greaterThanEqual(l, o.size))) return false;
    uint row = uint(l.z) * uint(o.size.y) + uint(l.y);
    return ((gSceneMajorants.words[o.words + row * o.wordsPerRow + uint(l.x) / 32u] >> (uint(l.x) % 32u)) & 1u) != 0u;
}

float majorantNextCrossing(MajorantDDA it, int a) {
    if (it.step[a] == 0) return 1.0 / 0.0;
    return (float(it.cell[a] + (it.step[a] > 0 ? 1 : 0)) - it.localOrigin[a]) / it.localDir[a];
}

// Starts a walk over [ray.tMin, ray.tMax] of a world-space ray through volume v's majorant grid.
MajorantDDA majorantDDABegin(uint v, Ray worldRay) {
    SceneVolume vol = sceneVolume(v);
    MajorantDDA it;
    it.base = vol.majorantOffset;
    it.densityScale = vol.params.densityScale;
    ivec3 origin = ivec3(gSceneMajorants.words[it.base], gSceneMajorants.words[it.base + 1u], gSceneMajorants.words[it.base + 2u]);
    float brick = float(gSceneMajorants.words[it.base + 3u]);
    it.dims = ivec3(gSceneMajorants.words[it.base + 4u], gSceneMajorants.words[it.base + 5u], gSceneMajorants.words[it.base + 6u]);
    Ray r = volumeRayToIndex(vol, worldRay);
    it.localOrigin = (r.o - vec3(origin)) / brick;
    it.localDir = r.d / brick;
    // Clip to the grid's box [0, dims] in cell units.
    vec3 invD = 1.0 / it.localDir;
    vec3 ta = -it.localOrigin * invD, tb = (vec3(it.dims) - it.localOrigin) * invD;
    vec3 tn = min(ta, tb), tf = max(ta, tb);
    float t0 = worldRay.tMin, t1 = worldRay.tMax;
    for (int a = 0; a < 3; ++a) {
        t0 = tn[a] > t0 ? tn[a] : t0;
        t1 = tf[a] < t1 ? tf[a] : t1;
    }
    it.t = t0;
    it.tEnd = t1;
    it.running = t0 < t1;
    vec3 p = it.localOrigin + t0 * it.localDir;
    it.cell = clamp(ivec3(floor(p)), ivec3(0), it.dims - 1);
    for (int a = 0; a < 3; ++a) it.step[a] = it.localDir[a] > 0.0 ? 1 : (it.localDir[a] < 0.0 ? -1 : 0);
    for (int a = 0; a < 3; ++a) it.tNext[a] = majorantNextCrossing(it, a);
    return it;
}

// Moves to the next cell; returns the t where the current one ends. Clears `running` past tEnd or the grid.
float majorantStep(inout MajorantDDA it) {
    int a = it.tNext.x < it.tNext.y ? (it.tNext.x < it.tNext.z ? 0 : 2) : (it.tNext.y < it.tNext.z ? 1 : 2);
    float tExit = max(min(it.tNext[a], it.tEnd), it.t);
    if (!(it.tNext[a] < it.tEnd)) {
        it.running = false;
    } else {
        it.cell[a] += it.step[a];
        if (it.cell[a] < 0 || it.cell[a] >= it.dims[a]) it.running = false;
        else it.tNext[a] = majorantNextCrossing(it, a);
    }
    it.t = tExit;
    return tExit;
}

// The next piece [t0, t1] of the walk with its constant majorant; false when the walk is over. (Regular and
// ratio tracking over segments, tests, debug views.)
bool majorantNextSegment(inout MajorantDDA it, out float t0, out float t1, out float mu_bar) {
    t0 = it.t, t1 = it.t, mu_bar = 0.0;
    if (!it.running) return false;
    mu_bar = it.densityScale * majorantCell(it.base, it.dims, it.cell);
    t1 = majorantStep(it);
    return true;
}

// Advances by optical depth tau (in majorant units) from the current position. On a tentative collision returns
// true with its t and mu_bar and tau = 0; the walk stays in that cell, so the next call continues from t.
// Returns false when the ray leaves the grid or passes tMax first (tau then holds what was left).
bool majorantAdvance(inout MajorantDDA it, inout float tau, out float t, out float mu_bar) {
    t = it.t, mu_bar = 0.0;
    int guard = 0;
    for (; it.running && guard < kMaxMajorantSteps; ++guard) {
        float mu = it.densityScale * majorantCell(it.base, it.dims, it.cell);
        int a = it.tNext.x < it.tNext.y ? (it.tNext.x < it.tNext.z ? 0 : 2) : (it.tNext.y < it.tNext.z ? 1 : 2);
        float tExit = max(min(it.tNext[a], it.tEnd), it.t);
        float dt = tExit - it.t;
        if (mu > 0.0 && mu * dt >= tau) {
            t = min(it.t + tau / mu, tExit);
            it.t = t;
            mu_bar = mu;
            tau = 0.0;
            return true;
        }
        tau -= mu * dt;
        majorantStep(it);
    }
    // Still running: the guard or the driver ended the walk (limits.glsl); report it as leaving the grid.
    if (it.running) noteLoopCut(uint(guard), uint(kMaxMajorantSteps), kCutMajorantWalk);
    t = it.t;
    return false;
}

// mu_bar at a world position (0 outside the grid).
float majorantAt(uint v, vec3 worldPos) {
    SceneVolume vol = sceneVolume(v);
    uint base = vol.majorantOffset;
    ivec3 origin = ivec3(gSceneMajorants.words[base], gSceneMajorants.words[base + 1u], gSceneMajorants.words[base + 2u]);
    float brick = float(gSceneMajorants.words[base + 3u]);
    ivec3 dims = ivec3(gSceneMajorants.words[base + 4u], gSceneMajorants.words[base + 5u], gSceneMajorants.words[base + 6u]);
    vec3 local = (volumeWorldToIndex(vol, worldPos) - vec3(origin)) / brick;
    if (any(lessThan(local, vec3(0.0))) || any(greaterThanEqual(local, vec3(dims)))) return 0.0;
    return vol.params.densityScale * majorantCell(base, dims, min(ivec3(local), dims - 1));
}

#endif
