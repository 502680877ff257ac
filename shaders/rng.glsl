// rng: a counter-based random number generator. A stream is a key (a hash of pixel, frame, path index, path
// segment and the run's seed) and a counter; draw n of a stream is hash(key, n), a pure function, so a segment's
// draws never depend on how many draws another segment used (ALGORITHMS.md section 1: per-segment streams, whose
// unused draws are the ghost tail), and replay can jump to any draw. Hash: pcg4d (Jarzynski & Olano 2020).
#ifndef GHOST_RNG_GLSL
#define GHOST_RNG_GLSL

struct Rng {
    uvec4 key;
    uint counter;  // draws taken so far
};

uvec4 pcg4d(uvec4 v) {
    v = v * 1664525u + 1013904223u;
    v.x += v.y * v.w; v.y += v.z * v.x; v.z += v.x * v.y; v.w += v.y * v.z;
    v ^= v >> 16u;
    v.x += v.y * v.w; v.y += v.z * v.x; v.z += v.x * v.y; v.w += v.y * v.z;
    return v;
}

// The stream of one path segment. `seed` is the run's seed (RenderContext::seed).
Rng rngCreate(uvec2 pixel, uint frame, uint pathIndex, uint segment, uint seed) {
    Rng r;
    r.key = pcg4d(pcg4d(uvec4(pixel, frame, pathIndex)) ^ uvec4(segment, seed, 0x9e3779b9u, 0x85ebca6bu));
    r.counter = 0u;
    return r;
}

// The stream of the next segment of the same path (same pixel, frame and path).
Rng rngSegment(Rng pathStream, uint segment) {
    Rng r;
    r.key = pcg4d(pathStream.key ^ uvec4(segment, 0x27d4eb2fu, segment * 0x165667b1u, 0xc2b2ae35u));
    r.counter = 0u;
    return r;
}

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
float rngNext(inout Rng r) { return float(rngNextUint(r) >> 8u) * (1.0 / 16777216.0); }
vec2 rngNext2(inout Rng r) {
    float a = rngNext(r);
    return vec2(a, rngNext(r));
}

// Moves to draw n of the stream (replay).
void rngSkipTo(inout Rng r, uint n) { r.counter = n; }

#endif
