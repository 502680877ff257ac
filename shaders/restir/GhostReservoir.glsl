// GhostReservoir: the reservoir of Ghost ReSTIR (ALGORITHMS.md section 4) and the events it can hold. A sample is a
// path in null-scattering primary sample space (its random numbers: the key of its stream set, pathStreams.glsl)
// together with one contribution event of that path (the event's type, segment and tentative-collision index);
// its target is p_hat = luminance(F) with F = f / p of that event without the Russian-roulette factor (the
// roulette's survival probability is part of the candidate's source pdf instead, so a replay never depends on it).
//
// std430 layout, 64 bytes:
//   offset  0  uvec4 pathKey     the path's stream key (Rng.key of pathStreamSalted(pixel, frame, 0, seed, salt))
//   offset 16  vec3  F           F of the selected event (RGB), in the domain of the pixel that owns the reservoir
//   offset 28  float W           unbiased contribution weight: the pixel estimate is F * W
//   offset 32  float M           confidence (number of candidates it summarizes; capped by temporal reuse)
//   offset 36  uint  event       type (bits 0-3, NullScatteringPath.glsl kPath*), segment (bits 4-15), path length
//                                (bits 16-23), flags (bits 24-31: kReservoirValid, kReservoirShiftFailed)
//   offset 40  uint  collision   tentative-collision index of a collision-emission event (else 0)
//   offset 44  float pHat        luminance(F) as written (the Shade pass checks it against F)
//   offset 48  vec3  x           where the event is (a light point, collision, hit point; the environment: the
//                                direction): for debug views and reprojection
//   offset 60  uint  settings    the sampler settings the path was drawn with: maxBounces (bits 0-15), MIS mode
//                                (bits 16-17); every replay of the sample uses them
#ifndef GHOST_RESTIR_RESERVOIR_GLSL
#define GHOST_RESTIR_RESERVOIR_GLSL

#include "math.glsl"

const uint kReservoirValid = 1u;        // holds a sample (M > 0 and a contribution event)
const uint kReservoirShiftFailed = 2u;  // debug: the last reuse could not shift this pixel's sample somewhere

struct GhostReservoir {
    uvec4 pathKey;
    vec3 F;
    float W;
    float M;
    uint event;
    uint collision;
    float pHat;
    vec3 x;
    uint settings;
};

GhostReservoir emptyReservoir() {
    GhostReservoir r;
    r.pathKey = uvec4(0u), r.F = vec3(0.0), r.W = 0.0, r.M = 0.0, r.event = 0u, r.collision = 0u, r.pHat = 0.0;
    r.x = vec3(0.0), r.settings = 0u;
    return r;
}

uint reservoirEventType(GhostReservoir r) { return r.event & 0xfu; }
uint reservoirSegment(GhostReservoir r) { return (r.event >> 4u) & 0xfffu; }
uint reservoirPathLength(GhostReservoir r) { return (r.event >> 16u) & 0xffu; }
uint reservoirFlags(GhostReservoir r) { return r.event >> 24u; }
bool reservoirValid(GhostReservoir r) { return (reservoirFlags(r) & kReservoirValid) != 0u && r.M > 0.0; }

uint packReservoirEvent(uint type, uint segment, uint pathLength, uint flags) {
    return (type & 0xfu) | ((segment & 0xfffu) << 4u) | (min(pathLength, 255u) << 16u) | (flags << 24u);
}

void setReservoirFlag(inout GhostReservoir r, uint flag, bool on) {
    uint flags = reservoirFlags(r);
    flags = on ? flags | flag : flags & ~flag;
    r.event = (r.event & 0x00ffffffu) | (flags << 24u);
}

uint packReservoirSettings(uint maxBounces, uint misMode) { return min(maxBounces, 0xffffu) | (misMode << 16u); }
uint reservoirMaxBounces(GhostReservoir r) { return r.settings & 0xffffu; }
uint reservoirMisMode(GhostReservoir r) { return (r.settings >> 16u) & 3u; }

// The target function of Ghost ReSTIR: no transmittance, the same at every stage.
float ghostTargetPdf(vec3 F) { return luminance(F); }

// Weighted reservoir sampling: the running sum and the choice so far (one uniform per candidate).
struct ReservoirStream {
    float wSum;
    float M;
};

bool streamCandidate(inout ReservoirStream s, float w, float u) {
    if (!(w > 0.0)) return false;
    s.wSum += w;
    return u * s.wSum < w;
}

#endif
