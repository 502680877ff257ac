// pathStreams: which random stream each decision of a null-scattering path draws from (docs/algorithms.md section 1,
// "Random numbers"). A path is (pixel, frame, sample index, run seed); its segment s (the flight from vertex s to
// vertex s + 1, s = 0 from the camera) tracks with its own stream, the decisions at the vertex that ends it
// (light choice and point, the next direction, Russian roulette) use another, and its shadow ray a third. A
// different number of null collisions in one segment therefore never shifts the draws of any other decision.
#ifndef GHOST_PATH_STREAMS_GLSL
#define GHOST_PATH_STREAMS_GLSL

#include "rng.glsl"

const uint kCameraStream = 0xfffffff0u;  // the sub-pixel position of the camera ray
const uint kLookupStream = 0xfffffff1u;  // the PathTracer's stochastic density lookups (volume/Volume.glsl)

// Salts: each pass that draws paths mixes its own constant into its streams, so two passes of one graph never draw
// correlated numbers. 0 is the PathTracer's (its images are what the reference renders hold).
const uint kSaltPathTracer = 0u;
const uint kSaltReSTIRInitial = 0x52535452u;   // the ReSTIR Initial pass's candidate paths
const uint kSaltReSTIRReuse = 0x52455553u;     // the random decisions of temporal and spatial reuse (not paths)

Rng pathStreamSalted(uvec2 pixel, uint frame, uint sampleIndex, uint seed, uint salt) {
    return rngCreate(pixel, frame, sampleIndex, salt, seed);
}
Rng pathStream(uvec2 pixel, uint frame, uint sampleIndex, uint seed) {
    return pathStreamSalted(pixel, frame, sampleIndex, seed, kSaltPathTracer);
}
Rng cameraStream(Rng path) { return rngSegment(path, kCameraStream); }
// Stochastic density lookups, one draw each, for the whole path: they choose among voxels, never a decision of
// the path itself, so no other stream's draws depend on how many lookups a walk made.
Rng lookupStream(Rng path) {
#ifdef GHOST_QMC_SAMPLER
    return rngWithoutQmc(rngSegment(path, kLookupStream));
#else
    return rngSegment(path, kLookupStream);
#endif
}
// Tentative collisions of segment s: two draws each (tau, event).
Rng segmentStream(Rng path, uint s) { return rngSegment(path, 3u * s); }
// The vertex ending segment s: light index, light point (2), direction (2, or 3 for a BSDF), roulette.
Rng vertexStream(Rng path, uint s) { return rngSegment(path, 3u * s + 1u); }
// The shadow ray of that vertex (ratio tracking: one draw per tentative collision, plus roulette draws).
Rng shadowStream(Rng path, uint s) { return rngSegment(path, 3u * s + 2u); }

#endif
