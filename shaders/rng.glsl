// rng: a counter-based random number generator. A stream is a key (a hash of pixel, frame, path index, path
// segment and the run's seed) and a counter; draw n of a stream is hash(key, n), a pure function, so a segment's
// draws never depend on how many draws another segment used (docs/algorithms.md section 1: per-segment streams, whose
// unused draws are the ghost tail), and replay can jump to any draw. Hash: pcg4d (Jarzynski & Olano 2020).
#ifndef GHOST_RNG_GLSL
#define GHOST_RNG_GLSL

uvec4 pcg4d(uvec4 v) {
    v = v * 1664525u + 1013904223u;
    v.x += v.y * v.w; v.y += v.z * v.x; v.z += v.x * v.y; v.w += v.y * v.z;
    v ^= v >> 16u;
    v.x += v.y * v.w; v.y += v.z * v.x; v.z += v.x * v.y; v.w += v.y * v.z;
    return v;
}

// A uniform float in [0, 1) from the top 24 bits of a 32-bit word.
float rngUnitFloat(uint x) { return float(x >> 8u) * (1.0 / 16777216.0); }

#ifdef GHOST_QMC_SAMPLER
#include "qmc.glsl"
// The first kQmcDraws draws of a stream with a QMC index come from its low-discrepancy sequences (qmc.glsl);
// later draws hash.
const uint kQmcDraws = 8u;
#endif

struct Rng {
    uvec4 key;
    uint counter;  // draws taken so far
#ifdef GHOST_QMC_SAMPLER
    uint qmcSeed;   // per pixel and stream, the same for every sample of the pixel
    uint qmcIndex;  // the sample's index in its pixel's sequence; kNoQmc: this stream only hashes
#endif
};

// The stream of one path segment. `seed` is the run's seed (RenderContext::seed).
Rng rngCreate(uvec2 pixel, uint frame, uint pathIndex, uint segment, uint seed) {
    Rng r;
    r.key = pcg4d(pcg4d(uvec4(pixel, frame, pathIndex)) ^ uvec4(segment, seed, 0x9e3779b9u, 0x85ebca6bu));
    r.counter = 0u;
#ifdef GHOST_QMC_SAMPLER
    r.qmcSeed = 0u, r.qmcIndex = kNoQmc;
#endif
    return r;
}

// The stream of the next segment of the same path (same pixel, frame and path).
Rng rngSegment(Rng pathStream, uint segment) {
    Rng r;
    r.key = pcg4d(pathStream.key ^ uvec4(segment, 0x27d4eb2fu, segment * 0x165667b1u, 0xc2b2ae35u));
    r.counter = 0u;
#ifdef GHOST_QMC_SAMPLER
    // The segment's sequences: seeded without frame or path index, so that a pixel's samples share them.
    r.qmcSeed = pcg4d(uvec4(pathStream.qmcSeed, segment, 0x7f4a7c15u, 0x94d049bbu)).x;
    r.qmcIndex = pathStream.qmcIndex;
#endif
    return r;
}

#ifdef GHOST_QMC_SAMPLER
// Gives `r` (a path's stream from rngCreate) low-discrepancy draws: sample `index` of the pixel's sequences,
// seeded by `pixelSeed` (a hash of the pixel and the run's seed, never of the frame or the path index).
Rng rngWithQmc(Rng r, uint pixelSeed, uint index) {
    r.qmcSeed = pixelSeed, r.qmcIndex = index;
    return r;
}
// The same stream without them (draws that stratification would not help).
Rng rngWithoutQmc(Rng r) {
    r.qmcIndex = kNoQmc;
    return r;
}
bool rngQmcDraw(Rng r, uint n) { return r.qmcIndex != kNoQmc && r.counter + n <= kQmcDraws; }
#endif

uint rngNextUint(inout Rng r) {
    uint v = pcg4d(uvec4(r.key.xyz, r.key.w ^ r.counter)).x;
    r.counter++;
    return v;
}

// Three independent 32-bit words from one hash (one draw of the stream).
uvec3 rngNextUint3(inout Rng r) {
    uvec3 v = pcg4d(uvec4(r.key.xyz, r.key.w ^ r.counter)).xyz;
    r.counter++;
    return v;
}

// Uniform in [0, 1): the top 24 bits.
// With GHOST_QMC_SAMPLER a stream's first draws come from its low-discrepancy sequences instead (rngWithQmc).
float rngNext(inout Rng r) {
#ifdef GHOST_QMC_SAMPLER
    if (rngQmcDraw(r, 1u)) return qmcSample1(r.qmcIndex, r.qmcSeed, r.counter++);
#endif
    return rngUnitFloat(rngNextUint(r));
}
// Two draws; with GHOST_QMC_SAMPLER one 2D point of a stratified pair.
vec2 rngNext2(inout Rng r) {
#ifdef GHOST_QMC_SAMPLER
    if (rngQmcDraw(r, 2u)) {
        vec2 v = qmcSample2(r.qmcIndex, r.qmcSeed, r.counter);
        r.counter += 2u;
        return v;
    }
#endif
    float a = rngNext(r);
    return vec2(a, rngNext(r));
}

// Moves to draw n of the stream (replay).
void rngSkipTo(inout Rng r, uint n) { r.counter = n; }

#endif
