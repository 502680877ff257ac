// Tracking: delta tracking and ratio tracking of one volume along a ray, on top of the majorant-grid walk
// (volume/MajorantDDA.glsl). ALGORITHMS.md section 1: one exponential optical depth per tentative collision,
// marched across majorant cells, never redrawn at cell boundaries; each tentative collision uses exactly two draws
// of the segment's stream (tau, then the event uniform; ratio tracking: tau only), so a segment consumes draws
// in proportion to its tentative collisions and its unused draws are its ghost tail.
//
// Extinction is grey: sigma_t = densityScale * density, sigma_s = albedo * sigma_t, sigma_a = (1 - albedo) *
// sigma_t (RGB), sigma_n = mu_bar - sigma_t. With an RGB albedo the event is chosen with scalar probabilities
// avg(sigma_a) / mu_bar (absorb), avg(sigma_s) / mu_bar (scatter), sigma_n / mu_bar (null), and a scatter carries
// the weight sigma_s / avg(sigma_s), which keeps the estimator unbiased per channel (ALGORITHMS.md section 0).
#ifndef GHOST_TRACKING_GLSL
#define GHOST_TRACKING_GLSL

#include "rng.glsl"
#include "volume/MajorantDDA.glsl"

// Tentative collisions one segment may take (a guard against a stuck walk; never reached in practice).
const uint kMaxTentativeCollisions = 1u << 20;

const uint kTrackEscaped = 0u;    // passed ray.tMax (or left the volume's majorant grid) without a real event
const uint kTrackAbsorbed = 1u;
const uint kTrackScattered = 2u;

// What delta tracking of one segment found.
struct DeltaTrackResult {
    uint event;              // kTrackEscaped, kTrackAbsorbed or kTrackScattered
    float t;                 // the real collision's t (absorbed, scattered); ray.tMax when escaped
    vec3 scatterWeight;      // at a scatter: sigma_s / avg(sigma_s) (1 for a grey albedo)
    vec3 emission;           // sum over tentative collisions of sigma_a / mu_bar * Le (times beta / r_u: radiance)
    float r_l_scale;         // product over null collisions of mu_bar / sigma_n (the light strategy's pdf ratio)
    uint collisions;         // tentative collisions (real and null)
    uint majorantViolations; // tentative collisions with sigma_t > mu_bar (a majorant too small: silent bias)
};

// The medium at a tentative collision: sigma_t and the RGB albedo.
float trackSigmaT(SceneVolume vol, vec3 x) { return volumeSigmaT(vol, x); }

// Delta tracking of volume v over [ray.tMin, ray.tMax] (ray.d unit). Emission is estimated at every tentative
// collision (pbrt-v4's scheme): unbiased for the emission integral and far less noisy than at absorptions only.
DeltaTrackResult deltaTrack(uint v, Ray ray, inout Rng rng) {
    DeltaTrackResult r;
    r.event = kTrackEscaped, r.t = ray.tMax, r.scatterWeight = vec3(1.0), r.emission = vec3(0.0);
    r.r_l_scale = 1.0, r.collisions = 0u, r.majorantViolations = 0u;
    SceneVolume vol = sceneVolume(v);
    bool emissive = (vol.params.flags & (kVolumeHasEmission | kVolumeHasTemperature)) != 0u;
    vec3 albedo = vol.params.albedo;
    MajorantDDA it = majorantDDABegin(v, ray);
    for (uint guard = 0u; guard < kMaxTentativeCollisions; ++guard) {
        // Sample the next tentative collision: one optical depth, marched across majorant cells.
        float tau = -log(1.0 - rngNext(rng)), t, mu_bar;
        if (!majorantAdvance(it, tau, t, mu_bar)) return r;
        r.collisions++;
        vec3 x = ray.o + t * ray.d;
        float sigma_t = trackSigmaT(vol, x);
        if (sigma_t > mu_bar * 1.0001) r.majorantViolations++;
        vec3 sigma_a = (1.0 - albedo) * sigma_t, sigma_s = albedo * sigma_t;

        // Add emission at the tentative collision.
        if (emissive) r.emission += sigma_a / mu_bar * volumeEmission(vol, x);

        // Choose absorption, real scattering or a null collision with one uniform.
        float e = rngNext(rng);
        float pAbsorb = (sigma_a.x + sigma_a.y + sigma_a.z) / (3.0 * mu_bar);
        float pScatter = (sigma_s.x + sigma_s.y + sigma_s.z) / (3.0 * mu_bar);
        if (e < pAbsorb) {
            r.event = kTrackAbsorbed, r.t = t;
            return r;
        }
        if (e < pAbsorb + pScatter) {
            r.event = kTrackScattered, r.t = t;
            r.scatterWeight = sigma_s / (pScatter * mu_bar);
            return r;
        }
        // Null collision: continue; the light strategy would have had to pass it as a null too.
        float sigma_n = max(mu_bar - sigma_t, 1e-7 * mu_bar);
        r.r_l_scale *= mu_bar / sigma_n;
    }
    return r;
}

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
    SceneVolume vol = sceneVolume(v);
    MajorantDDA it = majorantDDABegin(v, ray);
    // One exit at the end (no return inside the loop: keeps the inlined code simple for every compiler).
    for (uint guard = 0u; guard < kMaxTentativeCollisions && r.T > 0.0; ++guard) {
        float tau = -log(1.0 - rngNext(rng)), t, mu_bar;
        if (!majorantAdvance(it, tau, t, mu_bar)) break;
        r.collisions++;
        float sigma_t = trackSigmaT(vol, ray.o + t * ray.d);
        float P_n = max(1.0 - sigma_t / mu_bar, 0.0);
        r.T *= P_n;
        r.P_null *= P_n;
        // Russian roulette on a small transmittance.
        if (r.T > 0.0 && r.T < 0.05) r.T = rngNext(rng) < 0.75 ? 0.0 : r.T / 0.25;
    }
    if (!(r.T > 0.0)) r.T = 0.0;
    return r;
}

// Ratio tracking without roulette (tests and references): the product alone.
float ratioTrackTransmittance(uint v, Ray ray, inout Rng rng) {
    SceneVolume vol = sceneVolume(v);
    MajorantDDA it = majorantDDABegin(v, ray);
    float T = 1.0;
    for (uint guard = 0u; guard < kMaxTentativeCollisions; ++guard) {
        float tau = -log(1.0 - rngNext(rng)), t, mu_bar;
        if (!majorantAdvance(it, tau, t, mu_bar) || !(T > 0.0)) return T;
        T *= max(1.0 - trackSigmaT(vol, ray.o + t * ray.d) / mu_bar, 0.0);
    }
    return T;
}

#endif
