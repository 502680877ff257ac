// Tracking: delta tracking and ratio tracking of one volume along a ray, on top of the majorant-grid walk
// (volume/MajorantDDA.glsl). docs/algorithms.md section 1: one exponential optical depth per tentative collision,
// marched across majorant cells, never redrawn at cell boundaries; each tentative collision uses exactly two draws
// of the segment's stream (tau, then the event uniform; ratio tracking: tau only), so a segment consumes draws
// in proportion to its tentative collisions and its unused draws are its ghost tail.
//
// Extinction is grey: sigma_t = densityScale * density, sigma_s = albedo * sigma_t, sigma_a = (1 - albedo) *
// sigma_t (RGB), sigma_n = mu_bar - sigma_t. With an RGB albedo the event is chosen with scalar probabilities
// avg(sigma_a) / mu_bar (absorb), avg(sigma_s) / mu_bar (scatter), sigma_n / mu_bar (null), and a scatter carries
// the weight sigma_s / avg(sigma_s), which keeps the estimator unbiased per channel (docs/algorithms.md section 0).
#ifndef GHOST_TRACKING_GLSL
#define GHOST_TRACKING_GLSL

#include "limits.glsl"
#include "rng.glsl"
#include "volume/MajorantDDA.glsl"

// Tentative collisions one segment may take (a guard against a stuck walk; kCutTentative when reached).
const uint kMaxTentativeCollisions = 1u << 20;

const uint kTrackEscaped = 0u;    // passed ray.tMax (or left the volume's majorant grid) without a real event
const uint kTrackAbsorbed = 1u;
const uint kTrackScattered = 2u;
const uint kTrackNull = 3u;       // (one tentative collision) a null collision: the walk goes on

// sigma_t at a tentative collision, through the walk's lookup site (volume/Volume.glsl).
float trackSigmaT(inout DensityLookup l, vec3 x) { return densityLookupSigmaT(l, x); }

// P_null = sigma_n / mu_bar = 1 - sigma_t / mu_bar at a tentative collision, kept above 1e-7 so that the light
// strategy's ratio mu_bar / sigma_n stays finite (the same clamp everywhere a null probability is formed).
float nullProbability(float sigma_t, float mu_bar) { return max(1.0 - sigma_t / mu_bar, 1e-7); }

// ---- Delta tracking, one tentative collision at a time (the path sampler reports each collision's emission).

// A delta-tracking walk of one segment in progress.
struct DeltaTracker {
    MajorantDDA it;
    Ray ray;
    DensityLookup density;    // the volume (density.vol) and its lookup site
    bool emissive;
    uint collisions;          // tentative collisions so far
};

// One tentative collision: where, the medium there, its emission term and the event chosen.
struct TentativeCollision {
    float t, mu_bar, sigma_t;
    vec3 x;
    uint event;               // kTrackAbsorbed, kTrackScattered or kTrackNull
    vec3 emission;            // sigma_a / mu_bar * Le(x) (0 unless the volume emits)
    vec3 scatterWeight;       // at a scatter: sigma_s / avg(sigma_s) (1 for a grey albedo)
    float P_null;             // nullProbability(sigma_t, mu_bar)
    bool violation;           // sigma_t > mu_bar: the majorant is too small here (silent bias; counted)
};

DeltaTracker deltaTrackBegin(uint v, Ray ray) {
    DeltaTracker d;
    d.density = densityLookup(sceneVolume(v));
    d.ray = ray;
#ifdef GHOST_SCENE_NO_MEDIUM_EMISSION
    d.emissive = false;
#else
    d.emissive = (d.density.vol.params.flags & (kVolumeHasEmission | kVolumeHasTemperature)) != 0u;
#endif
    d.it = majorantDDABegin(v, ray);
    d.collisions = 0u;
    return d;
}

// The next tentative collision of the walk, with two draws of rng (tau, then the event uniform). False when the
// segment passes ray.tMax or leaves the grid first (the flight escapes).
bool deltaTrackNext(inout DeltaTracker d, inout Rng rng, out TentativeCollision c) {
    // Sample the next tentative collision: one optical depth, marched across majorant cells.
    float tau = -log(1.0 - rngNext(rng));
    c.event = kTrackNull, c.emission = vec3(0.0), c.scatterWeight = vec3(1.0), c.sigma_t = 0.0, c.P_null = 1.0;
    c.violation = false, c.x = vec3(0.0);
    if (!majorantAdvance(d.it, tau, c.t, c.mu_bar)) return false;
    d.collisions++;
    c.x = d.ray.o + c.t * d.ray.d;
    c.sigma_t = trackSigmaT(d.density, c.x);
    c.violation = c.sigma_t > c.mu_bar * 1.0001;
    vec3 albedo = d.density.vol.params.albedo;
    vec3 sigma_a = (1.0 - albedo) * c.sigma_t, sigma_s = albedo * c.sigma_t;

    // Emission at the tentative collision.
#ifndef GHOST_SCENE_NO_MEDIUM_EMISSION
    if (d.emissive) c.emission = sigma_a / c.mu_bar * volumeEmission(d.density.vol, c.x);
#endif

    // Choose absorption, real scattering or a null collision with one uniform.
    float e = rngNext(rng);
    float pAbsorb = (sigma_a.x + sigma_a.y + sigma_a.z) / (3.0 * c.mu_bar);
    float pScatter = (sigma_s.x + sigma_s.y + sigma_s.z) / (3.0 * c.mu_bar);
    c.P_null = nullProbability(c.sigma_t, c.mu_bar);
    if (e < pAbsorb) {
        c.event = kTrackAbsorbed;
    } else if (e < pAbsorb + pScatter) {
        c.event = kTrackScattered;
        c.scatterWeight = sigma_s / (pScatter * c.mu_bar);
    }
    return true;
}

// What delta tracking of one segment found.
struct DeltaTrackResult {
    uint event;              // kTrackEscaped, kTrackAbsorbed or kTrackScattered
    float t;                 // the real collision's t (absorbed, scattered); ray.tMax when escaped
    vec3 scatterWeight;      // at a scatter: sigma_s / avg(sigma_s) (1 for a grey albedo)
    vec3 emission;           // sum over tentative collisions of sigma_a / mu_bar * Le (times beta / r_u: radiance)
    float r_l_scale;         // product over null collisions of mu_bar / sigma_n (the light strategy's pdf ratio)
    uint collisions;         // tentative collisions (real and null)
    uint majorantViolations; // tentative collisions with sigma_t > mu_bar (a majorant too small: silent bias)
    uint nulls;              // null collisions before the real one (or before the end)
    float P_null;            // product of their null probabilities sigma_n / mu_bar (= 1 / r_l_scale)
    float logP_null;         // its logarithm, summed (the product underflows in long dense segments)
    float mu_bar;            // the majorant at the real collision (0 when escaped)
};

DeltaTrackResult deltaTrackResultInit(float tMax) {
    DeltaTrackResult r;
    r.event = kTrackEscaped, r.t = tMax, r.scatterWeight = vec3(1.0), r.emission = vec3(0.0);
    r.r_l_scale = 1.0, r.collisions = 0u, r.majorantViolations = 0u, r.nulls = 0u, r.P_null = 1.0, r.mu_bar = 0.0;
    r.logP_null = 0.0;
    return r;
}

// Folds one tentative collision into a segment's result; true when it ended the flight.
bool deltaTrackAdd(inout DeltaTrackResult r, TentativeCollision c) {
    r.collisions++;
    if (c.violation) r.majorantViolations++;
    r.emission += c.emission;
    if (c.event != kTrackNull) {
        r.event = c.event, r.t = c.t, r.mu_bar = c.mu_bar;
        if (c.event == kTrackScattered) r.scatterWeight = c.scatterWeight;
        return true;
    }
    // Null collision: continue; the light strategy would have had to pass it as a null too.
    r.nulls++;
    r.P_null *= c.P_null;
    r.logP_null += log(c.P_null);
    r.r_l_scale /= c.P_null;
    return false;
}

// Delta tracking of volume v over [ray.tMin, ray.tMax] (ray.d unit). Emission is estimated at every tentative
// collision (pbrt-v4's scheme): unbiased for the emission integral and far less noisy than at absorptions only.
DeltaTrackResult deltaTrack(uint v, Ray ray, inout Rng rng) {
    DeltaTrackResult r = deltaTrackResultInit(ray.tMax);
    DeltaTracker d = deltaTrackBegin(v, ray);
    uint i = 0u;
    for (; i < kMaxTentativeCollisions; ++i) {
        TentativeCollision c;
        if (!deltaTrackNext(d, rng, c) || deltaTrackAdd(r, c)) return r;
    }
    noteLoopCut(i, kMaxTentativeCollisions, kCutTentative);
    return r;
}

// ---- Ratio tracking.

// What ratio tracking of one segment found.
struct RatioTrackResult {
    float T;          // unbiased transmittance estimate (with Russian roulette once it is small)
    float P_null;     // product of sigma_n / mu_bar over the tentative collisions, without roulette (for MIS)
    uint collisions;
};

// Ratio tracking of volume v over [ray.tMin, ray.tMax]: T = prod (1 - sigma_t / mu_bar) over tentative collisions.
// Below T = 0.05 each further collision is survived with probability 0.25 (weight 4): one extra draw each.
RatioTrackResult ratioTrack(uint v, Ray ray, inout Rng rng) {
    RatioTrackResult r;
    r.T = 1.0, r.P_null = 1.0, r.collisions = 0u;
    DensityLookup density = densityLookup(sceneVolume(v));
    MajorantDDA it = majorantDDABegin(v, ray);
    // One exit at the end (no return inside the loop: keeps the inlined code simple for every compiler).
    bool done = false;
    uint i = 0u;
    for (; i < kMaxTentativeCollisions; ++i) {
        float tau = -log(1.0 - rngNext(rng)), t, mu_bar;
        if (!(r.T > 0.0) || !majorantAdvance(it, tau, t, mu_bar)) {
            done = true;
            break;
        }
        r.collisions++;
        float sigma_t = trackSigmaT(density, ray.o + t * ray.d);
        float P_n = max(1.0 - sigma_t / mu_bar, 0.0);
        r.T *= P_n;
        r.P_null *= P_n;
        // Russian roulette on a small transmittance.
        if (r.T > 0.0 && r.T < 0.05) r.T = rngNext(rng) < 0.75 ? 0.0 : r.T / 0.25;
    }
    if (!done) noteLoopCut(i, kMaxTentativeCollisions, kCutTentative);
    if (!(r.T > 0.0)) r.T = 0.0;
    return r;
}

// Ratio tracking without roulette (tests and references): the product alone.
float ratioTrackTransmittance(uint v, Ray ray, inout Rng rng) {
    DensityLookup density = densityLookup(sceneVolume(v));
    MajorantDDA it = majorantDDABegin(v, ray);
    float T = 1.0;
    uint i = 0u;
    for (; i < kMaxTentativeCollisions; ++i) {
        float tau = -log(1.0 - rngNext(rng)), t, mu_bar;
        if (!majorantAdvance(it, tau, t, mu_bar) || !(T > 0.0)) return T;
        T *= max(1.0 - trackSigmaT(density, ray.o + t * ray.d) / mu_bar, 0.0);
    }
    noteLoopCut(i, kMaxTentativeCollisions, kCutTentative);
    return T;
}

// ---- Tracking along a segment of known length with a given sequence of optical depths (the ghost shift).

// A sequence of exponential optical depths read from a stored stream the way delta tracking draws them: element
// i is -log(1 - draw 2i) (the tau of tentative collision i; the odd draws are event uniforms). When `mergedAt` is
// set, element mergedAt is `mergedTau` instead and every later element i reads draw 2(i + 1): the base segment's
// real-collision depth tau_n has been merged into the first ghost depth (docs/algorithms.md section 4, paper eq. 2:
// tau_tilde = tau_n + tau_{n+1}), so the sequence no longer mentions the real collision.
const uint kNoMerge = 0xffffffffu;
struct DepthSequence {
    Rng stream;
    uint mergedAt;
    float mergedTau;
    uint next;        // index of the next element
};

DepthSequence depthSequence(Rng stream, uint mergedAt, float mergedTau) {
    DepthSequence s;
    s.stream = stream, s.mergedAt = mergedAt, s.mergedTau = mergedTau, s.next = 0u;
    return s;
}

// Element i of the sequence (random access: the stream is counter based).
float depthSequenceAt(DepthSequence s, uint i) {
    if (i == s.mergedAt) return s.mergedTau;
    uint draw = 2u * (s.mergedAt != kNoMerge && i > s.mergedAt ? i + 1u : i);
    Rng r = s.stream;
    rngSkipTo(r, draw);
    return -log(1.0 - rngNext(r));
}

float depthSequenceNext(inout DepthSequence s) { return depthSequenceAt(s, s.next++); }

// The draw of the walk's lookup stream that element i of the sequence reads (replayable stochastic lookups,
// volume/Volume.glsl): the stored segment's tentative collision i, and from a merge on the next one (the merged
// element holds that one's depth too), so the stored real collision's draw stays with x_k and no two lookups of a
// shift share a draw. Every domain reads the sequence with the same merge (the stored n), so an element's lookup
// is the same draw wherever the walk goes.
uint depthSequenceLookup(DepthSequence s, uint i) { return s.mergedAt != kNoMerge && i >= s.mergedAt ? i + 1u : i; }

// What tracking toward a known end point with forced nulls found.
struct ForcedNullResult {
    uint nulls;          // elements consumed before the end: each is a null collision, forced null (never real)
    float P_null;        // product of their null probabilities: the ratio-tracking estimate of T to the end
    float logP_null;     // its logarithm, summed (the product underflows in long dense segments)
    uint crossing;       // index of the element whose depth crosses the end point
    float tauToEnd;      // the part of that element up to the end (majorant units)
    float tauPastEnd;    // the rest of it past the end
    float mu_bar;        // the majorant at the end point (0 outside the grid)
};

// Tracks volume v from ray.tMin to the end point ray.o + ray.tMax * ray.d consuming the sequence's depths while
// their running sum stays below the majorant optical depth to the end: every tentative collision before the end
// is a null (as in ratio tracking). The crossing element is split at the end point (inverse of eq. 2).
ForcedNullResult forcedNullTrack(uint v, Ray ray, inout DepthSequence seq) {
    ForcedNullResult r;
    r.nulls = 0u, r.P_null = 1.0, r.logP_null = 0.0, r.tauToEnd = 0.0, r.tauPastEnd = 0.0, r.crossing = seq.next;
    r.mu_bar = majorantAt(v, ray.o + ray.tMax * ray.d);
    DensityLookup density = densityLookup(sceneVolume(v));
    MajorantDDA it = majorantDDABegin(v, ray);
    uint i = 0u;
    for (; i < kMaxTentativeCollisions; ++i) {
        r.crossing = seq.next;
        float tau0 = depthSequenceNext(seq), tau = tau0, t, mu_bar;
        if (!majorantAdvance(it, tau, t, mu_bar)) {
            // Past the end: tau holds what is left of this element beyond it.
            r.tauPastEnd = tau, r.tauToEnd = tau0 - tau;
            return r;
        }
        r.nulls++;
        densityLookupAt(depthSequenceLookup(seq, r.crossing));
        float P_n = nullProbability(trackSigmaT(density, ray.o + t * ray.d), mu_bar);
        r.P_null *= P_n;
        r.logP_null += log(P_n);
    }
    noteLoopCut(i, kMaxTentativeCollisions, kCutTentative);
    return r;
}

#endif
