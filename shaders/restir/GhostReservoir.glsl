// GhostReservoir: the reservoir of Ghost ReSTIR (docs/algorithms.md section 4) and the events it can hold. A sample is a
// path in null-scattering primary sample space (its random numbers: the key of its stream set, pathStreams.glsl)
// together with one contribution event of that path (the event's type, segment and tentative-collision index);
// its target is p_hat = luminance(F) with F = f / p of that event without the Russian-roulette factor (the
// roulette's survival probability is part of the candidate's source pdf instead, so a replay never depends on it).
//
// A sample may carry a reconnection vertex x_k (the hybrid shift, restir/GhostShift.glsl): the first k >= 2 with
// x_{k-1} and x_k both rough (reconnectionRough) and |x_k - x_{k-1}| above the near-field distance, among the
// vertices before the event. Offsets replay the path up to x_{k-1}, reconnect to x_k through the ghost-
// reparameterized segment and continue with the same streams (leaving x_k along the stored direction when the
// event is past x_k). What is stored is the same in every domain the sample is shifted to: the stream key, x_k,
// the direction out of it, and the base segment's null count n (where the stream's real-collision depth is merged
// into the first ghost depth); only F, the target and `jacobian` (this domain's side of the Jacobian, eq. 3) change.
//
// Past x_k the path does not depend on where it came from: with the same streams, the same x_k and direction out of
// it, and the same scene, every later segment and the event are the same. So a sample whose event is past x_k
// caches the factor of F past x_k (`suffix`: F = beta_k suffix, with beta_k the throughput leaving x_k, which holds
// every factor before and at x_k; the sampler tracks the suffix as a throughput of its own, so a colour channel the
// prefix absorbed is still known), and a shift replays the prefix, reconnects, evaluates the scatter toward wk at
// x_k and multiplies (GhostShift.glsl) instead of tracing the rest again. Not cached: an emitter the path reaches straight from x_k (its NEE/BSDF MIS
// weight holds the phase or BSDF pdf at x_k, which depends on the direction into x_k; that shift traces the one
// segment past x_k); and every shift where the scene past x_k may differ between the two domains (a temporal shift
// while the medium changes): a reuse pass's `suffix` property says when it traces the rest again instead.
//
// The camera segment (segment 0, from the camera to x_1) is shifted by random replay, or, with the Initial pass's
// `cameraShift: copy`, by keeping its end (the `camera` word): a sample whose x_1 is a medium vertex keeps the
// distance t_1 of x_1 along the camera ray (the offset's x'_1 is at t_1 on its own ray, reached through forced nulls
// on the base segment's depth sequence with the real-collision depth merged into the first ghost depth, paper eq. 2;
// its event uniform is remapped into the scatter interval there); a sample whose camera segment has no real
// collision (it reaches a surface, a light or the environment) keeps that: the offset's camera segment is forced
// null up to where its own ray ends. Either way the offset's x'_1 moves smoothly with the pixel, where a replay of
// delta tracking's decisions from another ray draws an unrelated x'_1. This domain's side of that map's Jacobian,
// sigma_t(x_1) prod P_null (a surface or open end: prod P_null), is in `jacobian` with the reconnection's.
//
// std430 layout, 128 bytes:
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
//   offset 60  uint  settings    the sampler settings the path was drawn with: maxBounces (bits 0-13), emission
//                                events per collision (bit 14: Initial.emission collision, else per segment),
//                                stochastic lookups (bit 15), MIS mode (bits 16-17), shift (bits 18-19: kShiftHybrid,
//                                kShiftReplay, kShiftReconnection),
//                                camera copy (bit 20); every replay of the sample uses them. Bits 21-31: the colour's
//                                confidence (reservoirColourPaths), which belongs to the reservoir, not the path
//   offset 64  vec3  xk          the reconnection vertex x_k (a volume collision or a surface point)
//   offset 76  float jacobian    log of this domain's side of eq. 3: p(w|x_{k-1}) mu_bar(x_k) prod P_null |cos_k| /
//                                d^2, times p(w_k|in_k) when the event is past x_k (mu_bar only at a volume x_k,
//                                cos only at a surface x_k); J of a shift from here = exp(offset's - this)
//   offset 80  vec3  wk          the direction out of x_k (when the event is past x_k)
//   offset 92  uint  recon       k (bits 0-7; 0: no reconnection, the sample shifts by random replay), whether wk
//                                is used (bit 8), the base segment's null count n (bits 9-31)
//   offset 96  float nearField   the reconnection rule the sample was drawn with (every shift checks the same one):
//   offset 100 uint  rough       near-field distance (world units); the largest |g| of a rough medium vertex and the
//                                smallest roughness of a rough glossy surface (diffuse surfaces are rough), packed as
//                                two 16-bit unorms (packUnorm2x16: the Initial pass applies the packed values too)
//   offset 104 float t1          the distance of x_1 along the camera ray (camera mode kCameraToVolume)
//   offset 108 uint  camera      how the camera segment shifts (bits 0-1: kCameraReplay, kCameraToVolume,
//                                kCameraThrough) and its null count n_0 in this domain (bits 2-31)
//   offset 112 vec3  suffix      the cached suffix (flag kReservoirCachedSuffix): the factor of F past x_k, F = beta_k
//                                suffix (beta_k: the throughput leaving x_k along wk, the roulette excluded), which does not
//                                depend on the path before x_k while the scene past x_k stays the same; a shift that
//                                keeps it replays up to x_k, turns along wk and stops (restir/GhostShift.glsl)
//   offset 124 uint  colour      with flag kReservoirColour: the colour of the reservoir's expected estimate (the
//                                mean of F * W over the choices that led to its sample, which has the luminance
//                                pHat * W): its chroma (colour / luminance) minus F's, red and blue as two halves
//                                (packHalf2x16; green follows from the luminance), so a colour equal to F's is
//                                exact and a different one is kept to half precision of the difference;
//                                reservoirEstimate
#ifndef GHOST_RESTIR_RESERVOIR_GLSL
#define GHOST_RESTIR_RESERVOIR_GLSL

#include "math.glsl"
#include "path/CameraSegment.glsl"
#include "scatterVertex.glsl"

const uint kReservoirValid = 1u;        // holds a sample (M > 0 and a contribution event)
const uint kReservoirShiftFailed = 2u;  // debug: the last reuse could not shift this pixel's sample somewhere
const uint kReservoirSurfaceXk = 4u;    // the reconnection vertex is on a surface
const uint kReservoirShifted = 8u;      // the sample was shifted here from another domain (else drawn here)
const uint kReservoirCachedSuffix = 16u;  // `suffix` holds the factor of F past x_k (the event is past x_k and not an
                                          // emitter reached from x_k, whose MIS weight depends on the way into x_k)
const uint kReservoirColour = 64u;      // `colour` holds the expected estimate's chroma (reservoirEstimate)
const uint kReservoirBackground = 32u;   // stored at a background pixel (GBuffer.posW, gbuffer.glsl: no surface and no
                                          // medium on its camera ray) of that frame; set by the reuse passes

// Shift mappings (docs/algorithms.md section 4; the GhostReSTIR-Initial pass's `shift` property).
const uint kShiftHybrid = 0u;        // replay the prefix, reconnect at the first rough pair past x_1
const uint kShiftReplay = 1u;        // random replay only
const uint kShiftReconnection = 2u;  // reconnect as early as allowed (x_2): every vertex counts as rough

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
    vec3 xk;
    float jacobian;
    vec3 wk;
    uint recon;
    float nearField;
    uint rough;
    float t1;
    uint camera;
    vec3 suffix;
    uint colour;
};

GhostReservoir emptyReservoir() {
    GhostReservoir r;
    r.pathKey = uvec4(0u), r.F = vec3(0.0), r.W = 0.0, r.M = 0.0, r.event = 0u, r.collision = 0u, r.pHat = 0.0;
    r.x = vec3(0.0), r.settings = 0u;
    r.xk = vec3(0.0), r.jacobian = 0.0, r.wk = vec3(0.0), r.recon = 0u;
    r.nearField = 0.0, r.rough = packUnorm2x16(vec2(0.0, 1.0)), r.t1 = 0.0, r.camera = 0u, r.suffix = vec3(0.0);
    r.colour = 0u;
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

// settings bit 20: the camera segment shifts by keeping its end (cameraShift: copy), else by replay. Bits 21-31:
// how many paths the colour of the expected estimate averages, in sixteenths (reservoirColourPaths).
// Bit 15: the path's density lookups are stochastic, drawn from its walks' own streams (volume/Volume.glsl), so
// every replay draws them again the same way. Bit 14: its medium emission events are one per tentative collision
// (GHOST_COLLISION_EMISSION, `Initial.emission: collision`), else one per segment (GHOST_SEGMENT_EMISSION,
// path/NullScatteringPath.glsl); a kernel built for the other kind cannot replay the event (restir/GhostShift.glsl).
#ifdef GHOST_COLLISION_EMISSION
const bool gCollisionEmission = true;
#else
const bool gCollisionEmission = false;
#endif
const uint kSettingsCollisionEmission = 1u << 14u;
const uint kSettingsCameraCopy = 1u << 20u;
const uint kSettingsStochasticLookup = 1u << 15u;
const uint kSettingsColourPathsShift = 21u;
uint packReservoirSettings(uint maxBounces, uint misMode, uint shift, bool cameraCopy, bool stochasticLookup,
                           bool collisionEmission) {
    return min(maxBounces, 0x3fffu) | (misMode << 16u) | (shift << 18u) | (cameraCopy ? kSettingsCameraCopy : 0u) |
           (stochasticLookup ? kSettingsStochasticLookup : 0u) |
           (collisionEmission ? kSettingsCollisionEmission : 0u);
}
uint reservoirMaxBounces(GhostReservoir r) { return r.settings & 0x3fffu; }
bool reservoirCollisionEmission(GhostReservoir r) { return (r.settings & kSettingsCollisionEmission) != 0u; }
bool reservoirStochasticLookup(GhostReservoir r) { return (r.settings & kSettingsStochasticLookup) != 0u; }
uint reservoirMisMode(GhostReservoir r) { return (r.settings >> 16u) & 3u; }
uint reservoirShift(GhostReservoir r) { return (r.settings >> 18u) & 3u; }

// How the camera segment shifts (the `camera` word: path/CameraSegment.glsl kCamera*) and its null count.
uint reservoirCameraMode(GhostReservoir r) { return r.camera & 3u; }
uint reservoirCameraNulls(GhostReservoir r) { return r.camera >> 2u; }
uint packCamera(uint mode, uint nulls) { return mode | (min(nulls, 0x3fffffffu) << 2u); }

uint reservoirK(GhostReservoir r) { return r.recon & 0xffu; }
// Whether shifting the sample has a Jacobian other than 1 (a reconnection, or a camera segment that keeps its end).
bool reservoirHasJacobian(GhostReservoir r) { return (r.recon & 0xffu) != 0u || (r.camera & 3u) != kCameraReplay; }
bool reservoirHasDirOut(GhostReservoir r) { return (r.recon & 0x100u) != 0u; }
uint reservoirBaseNulls(GhostReservoir r) { return r.recon >> 9u; }
uint packReconnection(uint k, bool hasDir, uint nulls) {
    return min(k, 0xffu) | (hasDir ? 0x100u : 0u) | (min(nulls, 0x7fffffu) << 9u);
}

// The reconnection rule (stored with the sample: every shift of it applies the same one).
struct ReconnectionRule {
    uint shift;
    float nearField, maxAbsG, minRough;
};
ReconnectionRule reservoirRule(GhostReservoir r) {
    vec2 rough = unpackUnorm2x16(r.rough);
    return ReconnectionRule(reservoirShift(r), r.nearField, rough.x, rough.y);
}
bool reservoirHasSuffix(GhostReservoir r) { return (reservoirFlags(r) & kReservoirCachedSuffix) != 0u; }
// A vertex a reconnection may use: a medium vertex with |g| <= maxAbsG, a diffuse surface or a glossy one at least
// minRough rough (every vertex under kShiftReconnection).
bool reconnectionRough(ReconnectionRule rule, ScatterVertex v) {
    if (rule.shift == kShiftReconnection) return true;
    if (v.surface) return v.material.metallic <= 0.0 || v.material.roughness >= rule.minRough;
    return abs(v.g) <= rule.maxAbsG;
}
// Whether the pair (x_{j-1}, x_j) is a reconnection pair.
bool reconnectionPair(ReconnectionRule rule, bool roughA, vec3 a, bool roughB, vec3 b) {
    return rule.shift != kShiftReplay && roughA && roughB && distance(a, b) > rule.nearField;
}

// The target function of Ghost ReSTIR: no transmittance, the same at every stage.
float ghostTargetPdf(vec3 F) { return luminance(F); }

// The colour's confidence: how many paths' colours the pixel's expected estimate averages, as a count from the
// confidences M of the stages that combined it and from the settings only, never from whether a sample was found:
// a share of the pixel's estimate built from it (Spatial.colourVariance) must not depend on this frame's samples, or
// it would be biased (a first version that counted only the candidates with a contribution, and read 1 wherever the
// reservoir held no sample, raised the sky-lit blob's mean by 0.3%, 16 of 16 seeds). 1 for one sample's colour and
// for Initial's estimate (its path's whole contribution); the temporal identity's running mean adds its
// candidates' (TemporalCombine.glsl). Kept in settings bits 21-31 as sixteenths (1 to 127.9), whatever the
// reservoir holds; setReservoirColour resets it to 1.
float reservoirColourPaths(GhostReservoir r) {
    uint q = r.settings >> kSettingsColourPathsShift;
    return q != 0u ? float(q) / 16.0 : 1.0;
}
void setReservoirColourPaths(inout GhostReservoir r, float n) {
    uint q = uint(clamp(round(n * 16.0), 16.0, 2047.0));
    r.settings = (r.settings & ((1u << kSettingsColourPathsShift) - 1u)) | (q << kSettingsColourPathsShift);
}
// The paths a weighted mean (a X + b Y) / (a + b) of two independent estimates averages (X of n_x paths, Y of
// n_y): the count whose variance 1 / n is the mean's, (a^2 / n_x + b^2 / n_y) / (a + b)^2.
float meanColourPaths(float a, float n_x, float b, float n_y) {
    float v = a * a / max(n_x, 1.0) + b * b / max(n_y, 1.0);
    return v > 0.0 ? (a + b) * (a + b) / v : 1.0;
}

// The pixel estimate of reservoir r: F * W, or, with kReservoirColour, its expectation over the resampling
// choices that led to r's sample (the same luminance pHat * W, the colour averaged over the candidates: each stage
// that can sets it, docs/algorithms.md section 4). Unbiased either way, since each is an (iterated) conditional
// expectation of F * W.
vec3 reservoirEstimate(GhostReservoir r) {
    if (!reservoirValid(r)) return vec3(0.0);
    if ((reservoirFlags(r) & kReservoirColour) == 0u) return r.F * r.W;
    vec3 chromaF = r.F / r.pHat;
    vec2 rb = max(vec2(chromaF.r, chromaF.b) + unpackHalf2x16(r.colour), vec2(0.0));
    float g = max((1.0 - 0.2126 * rb.x - 0.0722 * rb.y) / 0.7152, 0.0);
    return r.pHat * r.W * vec3(rb.x, g, rb.y);
}

// Keeps H as r's expected estimate (its luminance must be r's pHat * W: only its chroma is stored, relative to r.F's),
// or (`on` false, or H or F without luminance) clears it, so that F * W is the estimate again. Call it once r.F and
// r.pHat are final.
void setReservoirColour(inout GhostReservoir r, vec3 H, bool on) {
    float l = luminance(H);
    bool ok = on && l > 0.0 && r.pHat > 0.0 && isFiniteVec(H) && all(greaterThanEqual(H, vec3(0.0)));
    vec3 d = H / l - r.F / r.pHat;
    r.colour = ok ? packHalf2x16(vec2(d.r, d.b)) : 0u;
    setReservoirFlag(r, kReservoirColour, ok);
    setReservoirColourPaths(r, 1.0);
}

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

// The end of a resampling step (temporal and spatial reuse): the chosen sample r with confidence M and W = wSum /
// p_hat(F(r)); where there is no weight, or F is not finite, an invalid empty sample that keeps M.
void finishReservoir(inout GhostReservoir r, float M, float wSum) {
    r.M = M;
    r.pHat = ghostTargetPdf(r.F);
    r.W = r.pHat > 0.0 ? wSum / r.pHat : 0.0;
    if (!(r.W > 0.0) || !isFiniteVec(r.F)) {
        r.W = 0.0, r.F = vec3(0.0), r.pHat = 0.0;
        setReservoirFlag(r, kReservoirValid, false);
    }
}

#endif
