// directLighting: next-event estimation at a scattering vertex with ratio-tracked shadow rays, and the pdf a
// unidirectional path needs when it reaches an emitter, both under the null-scattering MIS of docs/algorithms.md
// section 2 (pbrt-v4 VolPathIntegrator with grey extinction):
//   NEE:     L += beta * f * T_ratio * Le / (p_l + p_scatter(wi) * P_null)     (P_null = prod sigma_n / mu_bar)
//   emitter: L += beta * Le / (r_u + r_l * p_l),  r_l = r_u / p_scatter * prod mu_bar / sigma_n (tracked nulls)
// Quad lights are not in the BVH: they are opaque one- or two-sided sheets found by quadLightsIntersect (the
// first gScene.quadLightCount entries of the light list are scanned; scene-file lights come first), so a path
// ends on them and they shadow other lights, as area lights on shapes do in pbrt. The medium is volume 0.
#ifndef GHOST_DIRECT_LIGHTING_GLSL
#define GHOST_DIRECT_LIGHTING_GLSL

#include "bvh.glsl"
#include "envmap.glsl"
#include "lights.glsl"
#include "scatterVertex.glsl"
#include "volume/RegularTracking.glsl"
#include "volume/Tracking.glsl"

// Which strategies reach emitters (light list entries; volume emission is always counted at collisions).
const uint kMisNee = 0u;    // next-event estimation only (emitter hits after a scatter add nothing)
const uint kMisPhase = 1u;  // phase/BSDF sampling only (NEE only for delta lights, which sampling cannot hit)
const uint kMisBoth = 2u;   // both, weighted by the null-scattering balance heuristic

// t of the ray's crossing of quad light l in (tMin, tMax), or +inf.
float quadLightIntersect(PackedLight l, Ray ray) {
    vec3 n = cross(l.e1, l.e2);
    float denom = dot(n, ray.d);
    if (denom == 0.0) return kInf;
    float t = dot(n, l.position - ray.o) / denom;
    if (!(t > ray.tMin && t < ray.tMax)) return kInf;
    vec3 p = ray.o + t * ray.d - l.position;
    float nn = dot(n, n);
    float a = dot(cross(p, l.e2), n) / nn, b = dot(cross(l.e1, p), n) / nn;
    return (a >= 0.0 && a <= 1.0 && b >= 0.0 && b <= 1.0) ? t : kInf;
}

// The nearest quad light on the ray; returns its t (+inf: none).
float quadLightsIntersect(Ray ray, out uint light) {
    light = 0xffffffffu;
    float tBest = kInf;
    for (uint i = 0u; i < min(gScene.quadLightCount, gScene.lightCount); ++i) {
        PackedLight l = gSceneLights.lights[i];
        if (l.type != kLightQuad) continue;
        Ray r = ray;
        r.tMax = min(ray.tMax, tBest);
        float t = quadLightIntersect(l, r);
        if (t < tBest) tBest = t, light = i;
    }
    return tBest;
}

// Where a ray first meets a surface (BVH) or a quad light: the t of that end (+inf: neither). `onSurface`: a mesh
// triangle `hit`; `quad`: the quad light's index (0xffffffff: none; a quad in front of the surface wins).
float closestSurfaceOrQuad(Ray ray, out TriangleHit hit, out bool onSurface, out uint quad) {
    onSurface = bvhClosestHit(ray, hit);
    Ray toHit = ray;
    toHit.tMax = onSurface ? hit.t : kInf;
    float tQuad = quadLightsIntersect(toHit, quad);
    if (!isinf(tQuad)) onSurface = false;
    return min(tQuad, toHit.tMax);
}

// Solid-angle pdf with which NEE from `ref` would have chosen light `li` at point p (normal n) or, for the
// environment, direction d: the light's pmf times its pdf. 0 for a light NEE cannot sample.
float lightChoicePdf(uint li, vec3 ref, vec3 p, vec3 n, vec3 d) {
    if (li >= gScene.lightCount) return 0.0;
    if (li == gScene.environmentLight) return lightPmf(li) * envPdf(d);
    return lightPmf(li) * lightPdf(gSceneLights.lights[li], ref, p, n);
}

// MIS weight of a unidirectional path reaching emitter li (p_l from lightChoicePdf) with the path's r_u, r_l
// (r_l = r_u / p_scatter * nulls since the last scattering vertex); `direct`: no scattering vertex yet.
float emitterHitWeight(uint mode, bool direct, float p_l, float r_u, float r_l) {
    if (direct || mode == kMisPhase || !(p_l > 0.0)) return 1.0 / r_u;
    if (mode == kMisNee) return 0.0;
    return 1.0 / (r_u + r_l * p_l);
}

// The light sample next-event estimation drew at a vertex and what it gave (a resampler keeps it).
struct NeeSample {
    vec3 contribution;  // f * T * Le * misWeight / p (the caller multiplies by beta); 0 when the sample failed
    uint light;         // light index; 0xffffffff when there are no lights
    vec3 wi;            // unit direction from the vertex to the light point
    float distance;     // to the light point (+inf: the environment)
    vec3 p;             // the light point (the environment: wi)
    float pdf;          // solid-angle density of the light strategy, pmf * pdf (delta lights: the pmf)
    vec3 Le;            // radiance arriving along -wi (point / spot: intensity / distance^2)
    float T;            // the shadow ray's transmittance estimate (0: blocked)
    float misWeight;    // p_l / (p_l + p_scatter * P_null); 1 for delta lights and NEE-only
    bool delta;
    uint collisions;    // the shadow ray's tentative collisions (voxel steps with regular tracking)
};

// Next-event estimation at v: one light by power, one point on it, a shadow ray (BVH, quad lights, ratio-tracked
// medium: ratio tracking, or with `regular` the exact transmittance of the voxel DDA, which is then also the
// phase strategy's pdf of passing). Draws 3 numbers of the vertex stream and the shadow stream's.
NeeSample sampleDirectLight(ScatterVertex v, uint mode, bool regular, inout Rng vertexRng, Rng shadowRng) {
    NeeSample n;
    n.contribution = vec3(0.0), n.light = 0xffffffffu, n.wi = vec3(0.0), n.distance = kInf, n.p = vec3(0.0);
    n.pdf = 0.0, n.Le = vec3(0.0), n.T = 0.0, n.misWeight = 0.0, n.delta = false, n.collisions = 0u;
    float uLight = rngNext(vertexRng);
    vec2 u = rngNext2(vertexRng);
    if (gScene.lightCount == 0u) return n;
    float pmf;
#ifdef GHOST_QMC_SAMPLER
    // The PathTracer's stratified draws (qmc.glsl): the light is chosen with the point's first coordinate, which
    // is then rescaled within the chosen light's share of [0, 1), so the paths that pick one light keep a
    // stratified set of points on it (a choice from a draw of its own would leave each light a random subset of
    // the pixel's points). Still uniform and independent of the choice, so unbiased; uLight goes unused.
    n.light = sampleLightIndex(u.x, pmf);
    if (pmf > 0.0) u.x = clamp((u.x - gSceneLightCdf.cdf[n.light]) / pmf, 0.0, 0.99999994);
#else
    n.light = sampleLightIndex(uLight, pmf);
#endif
    float pdf;
    if (n.light == gScene.environmentLight) {
        n.wi = envSample(u, n.Le, pdf);
        n.p = n.wi;
    } else {
        LightSample s = sampleLight(gSceneLights.lights[n.light], v.x, u);
        n.wi = s.wi, n.Le = s.L, pdf = s.pdf, n.distance = s.distance, n.delta = s.delta, n.p = s.p;
    }
    n.pdf = n.delta ? pmf : pmf * pdf;
    if (!n.delta && mode == kMisPhase) return n;
    if (!(pdf > 0.0) || !(pmf > 0.0) || n.Le == vec3(0.0)) return n;
    vec3 f = scatterEval(v, n.wi);
    if (f == vec3(0.0)) return n;

    // Visibility: surfaces and quad lights strictly before the light point.
    Ray shadow = makeRay(scatterRayOrigin(v, n.wi), n.wi, 0.0, isinf(n.distance) ? kInf : n.distance * (1.0 - 1e-4));
    uint blocker;
    if (bvhAnyHit(shadow) || !isinf(quadLightsIntersect(shadow, blocker))) return n;

    // Transmittance by ratio tracking; P_null is the phase strategy's probability of passing the same nulls.
    float P_null = 1.0;
    n.T = 1.0;
    if (gScene.volumeCount > 0u && regular) {
        n.T = regularTransmittance(0u, shadow, n.collisions);
        P_null = n.T;
    } else if (gScene.volumeCount > 0u) {
        RatioTrackResult rt = ratioTrack(0u, shadow, shadowRng);
        n.T = rt.T, P_null = rt.P_null, n.collisions = rt.collisions;
    }
    if (!(n.T > 0.0)) return n;

    n.misWeight = (n.delta || mode == kMisNee) ? 1.0 : n.pdf / (n.pdf + scatterPdf(v, n.wi) * P_null);
    n.contribution = f * n.T * n.Le * n.misWeight / n.pdf;
    return n;
}

#endif
