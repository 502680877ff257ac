// BaselineTarget: the path contribution F of a Baseline sample (restir/BaselineReservoir.glsl) in a domain, with the
// transmittance of one stage (docs/algorithms.md section 3, docs/baseline-notes.md section 2): T~ (ray marching on a
// pyramid level at a fixed step) during reuse, the exact T (trilinear at full resolution) at final shading. The
// target is p_hat = luminance(F). A domain is one pixel of one frame: its camera ray (the sub-pixel position drawn
// from the pixel's camera stream, the same at every stage) under that frame's camera and that frame's density.
//
// F in the measure the shift copies (dt along the camera ray, the light index with its choice probability, the two
// light uniforms), with x = o + depth d, sigma_t at full resolution (trilinear), T_c = T(o, x):
//   volume vertex, own emission:   T_c sigma_a(x) Le(x)
//   volume vertex, light sample:   T_c sigma_s(x) f_p(d, wi) Le(y) T(x, y) V(x, y) / (pdf_light(wi) pmf(light))
//   camera ray's end, own emission: T(o, end) Le(end)  (environment, quad light, emissive surface)
//   camera ray's end on a surface, light sample: T(o, end) f_s |cos| Le T V / (pdf_light pmf)
// where pdf_light is the solid-angle density of the light point from x (uniform by area, or the environment map's),
// so F is the integrand in the light's primary sample space: the copy of (light, uniforms) has Jacobian 1 from any
// vertex, and so has the copy of depth.
//
// Needs the scene (set 1) and the density pyramid (set 2) bound. Walks that stop before their end add to
// `truncations` (counted by the kernels; the tests require zero).
#ifndef GHOST_RESTIR_BASELINE_TARGET_GLSL
#define GHOST_RESTIR_BASELINE_TARGET_GLSL

#include "volume/ApproxTransmittance.glsl"  // first: the regular walk then reads pyramid levels
#include "camera.glsl"
#include "directLighting.glsl"
#include "pathStreams.glsl"
#include "restir/BaselineReservoir.glsl"
#include "scene/Emission.glsl"
#include "scene/Surface.glsl"

// The camera ray of a domain: pixel `pixel` of an output of `size` pixels in frame `frame` (ctx.frame), with this
// frame's camera or (`previous`) last frame's; the sub-pixel position comes from the pixel's camera stream.
Ray baselineCameraRay(uvec2 pixel, uvec2 size, uint frame, uint seed, bool previous) {
    Rng cam = cameraStream(pathStreamSalted(pixel, frame, 0u, seed, kSaltBaseline));
    vec2 film = (vec2(pixel) + rngNext2(cam)) * gScene.camera.resolution / vec2(size);
    return previous ? cameraRayPrevious(gScene.camera, film) : cameraRay(gScene.camera, film);
}

// Where a camera ray ends: the closest surface or quad light, else the environment.
struct BaselineRayEnd {
    float t;               // +inf: the environment
    bool surface;          // a mesh surface (it reflects light samples)
    vec3 emission;         // radiance the end sends back along the ray
    bool emitterIsLight;   // that emission is a light's (light samples reach it): the environment, a quad, a triangle light
    ScatterVertex vertex;  // the surface vertex (surface only)
};

BaselineRayEnd baselineRayEnd(Ray ray) {
    BaselineRayEnd e;
    e.t = kInf, e.surface = false, e.emission = vec3(0.0), e.vertex = mediumVertex(vec3(0.0), ray.d, 0.0);
    e.emitterIsLight = true;
    TriangleHit hit;
    bool onSurface;
    uint quad;
    float t = closestSurfaceOrQuad(ray, hit, onSurface, quad);
    vec3 n;
    if (quad != 0xffffffffu) {  // quads are opaque emitters
        e.t = t, e.emission = areaLightRadianceAlong(quad, ray.d, n);
        return e;
    }
    if (!onSurface) {
        e.emission = envEval(ray.d);
        return e;
    }
    SurfaceHit sh = surfaceAt(ray, hit);
    Material m = sceneMaterial(sh.material);
    e.emitterIsLight = surfaceEmission(sh, m, ray.d, e.emission, n) != 0xffffffffu;
    e.t = hit.t, e.surface = true;
    e.vertex = surfaceVertex(sh.position, ray.d, sh.shadingNormal, sh.geometricNormal, m);
    return e;
}

// The transmittance a stage uses: exact (full resolution, trilinear) or T~ on `level` at `stepVoxels`, of `copy`
// (kPyramidDensity, or kPyramidPreviousDensity for last frame's domain).
struct BaselineTr {
    bool exact;
    uint level;
    float stepVoxels;
    uint copy;
};

BaselineTr baselineTTilde(uint level, float stepVoxels, uint copy) { return BaselineTr(false, level, stepVoxels, copy); }
BaselineTr baselineTExact(uint copy) { return BaselineTr(true, 0u, 0.0, copy); }

float baselineTransmittance(BaselineTr m, Ray ray, inout uint truncations) {
    return m.exact ? sceneT(ray, m.copy, truncations) : sceneTTilde(ray, m.level, m.copy, m.stepVoxels, truncations);
}

// The light sample (light `li`, uniforms u) seen from vertex v: f Le T V / (pdf_light pmf), 0 when it fails.
vec3 baselineLightTerm(ScatterVertex v, uint li, vec2 u, BaselineTr m, inout uint truncations) {
    if (li >= gScene.lightCount) return vec3(0.0);
    float pmf = lightPmf(li);
    vec3 wi, Le;
    float pdf, distance = kInf;
    if (li == gScene.environmentLight) {
        wi = envSample(u, Le, pdf);
    } else {
        LightSample s = sampleLight(gSceneLights.lights[li], v.x, u);
        wi = s.wi, Le = s.L, pdf = s.pdf, distance = s.distance;
    }
    if (!(pdf > 0.0) || !(pmf > 0.0) || Le == vec3(0.0)) return vec3(0.0);
    vec3 f = scatterEval(v, wi);
    if (f == vec3(0.0)) return vec3(0.0);
    // Visibility: surfaces and quad lights strictly before the light point, then the medium.
    Ray shadow = makeRay(scatterRayOrigin(v, wi), wi, 0.0, isinf(distance) ? kInf : distance * (1.0 - 1e-4));
    uint blocker;
    if (bvhAnyHit(shadow) || !isinf(quadLightsIntersect(shadow, blocker))) return vec3(0.0);
    return f * Le * (baselineTransmittance(m, shadow, truncations) / (pdf * pmf));
}

// The medium at a volume vertex: sigma_t at full resolution (trilinear) of the domain's density copy.
float baselineSigmaT(vec3 x, uint copy) { return gScene.volumeCount > 0u ? pyramidSigmaT(0u, x, 0u, copy, true) : 0.0; }

// A volume vertex at x reached along dIn, with the density of `copy`: false where the full-resolution density is 0
// (or there is no volume); else the vertex, what scattering there multiplies by besides f_p (albedo sigma_t) and
// its emission term ((1 - albedo) sigma_t Le).
bool baselineMediumVertex(vec3 x, vec3 dIn, uint copy, out ScatterVertex v, out vec3 scale, out vec3 E) {
    v = mediumVertex(x, dIn, 0.0), scale = vec3(1.0), E = vec3(0.0);
    float sigma_t = baselineSigmaT(x, copy);
    if (!(sigma_t > 0.0)) return false;
    SceneVolume vol = sceneVolume(0u);
    v = mediumVertex(x, dIn, vol.params.anisotropy);
    scale = vol.params.albedo * sigma_t;
    E = (1.0 - vol.params.albedo) * sigma_t * volumeEmission(vol, x);
    return true;
}

// The vertex where a ray ends (e): a surface scatters (scale 1); its emission counts at the first vertex whatever
// it is, after a bounce only when no light sample reaches it.
void baselineEndVertex(BaselineRayEnd e, bool first, out ScatterVertex v, out vec3 scale, out vec3 E, out bool scatters) {
    v = e.vertex, scale = vec3(1.0), scatters = e.surface;
    E = first || !e.emitterIsLight ? e.emission : vec3(0.0);
}

// Distance samples along `ray` (its tMax the ray's end) on a conservative level; without a volume every sample
// passes the end with probability 1.
DistanceSamples baselineDistances(Ray ray, uint level, uint count, inout Rng rng) {
    DistanceSamples d;
    d.t = vec4(ray.tMax), d.pdf = vec4(1.0), d.T = vec4(1.0), d.count = count, d.escaped = (1u << count) - 1u;
    d.truncated = false;
    if (gScene.volumeCount > 0u) d = approxSampleDistances(0u, ray, level, kPyramidConservative, count, rng);
    return d;
}

// Arrives at a vertex of a sample: at distance t along `ray` (a volume vertex; it must lie before the ray's end, at
// full-resolution density above 0) or, for t = kBaselineNoVertex, where the ray ends. F is multiplied by the
// segment's transmittance; v is the vertex, `scale` what scattering there multiplies by besides f (albedo sigma_t
// in the medium, 1 on a surface), E the emission the sample may end with there (at the first vertex whatever the
// camera ray ends on; after a bounce only emission no light sample reaches: volume emission, emissive surfaces
// outside the light list) and `scatters` whether a bounce or light sample may leave it. False: no vertex there.
bool baselineArrive(Ray ray, float t, bool first, BaselineTr m, inout vec3 F, out ScatterVertex v, out vec3 scale,
                    out vec3 E, out bool scatters, inout uint truncations) {
    BaselineRayEnd e = baselineRayEnd(ray);
    Ray seg = ray;
    if (t < kBaselineNoVertex) {
        if (!(t < e.t) || !baselineMediumVertex(ray.o + t * ray.d, ray.d, m.copy, v, scale, E)) return false;
        scatters = true;
        seg.tMax = t;
    } else {
        baselineEndVertex(e, first, v, scale, E, scatters);
        seg.tMax = e.t;
    }
    F *= baselineTransmittance(m, seg, truncations);
    return true;
}

// Keeps a running product F within float range: F = mantissa * exp(logF), the mantissa's largest component 1.
void baselineRenormalize(inout vec3 F, inout float logF) {
    float m = maxComponent(F);
    if (!(m > 0.0) || isinf(m)) return;
    F /= m;
    logF += log(m);
}

// F of a sample in the domain with camera ray `cam` and transmittance m, in the sample's scale (divided by
// exp(r.logScale), BaselineReservoir.glsl): the first vertex at r.depth on the camera ray, then its k extra
// bounces (read from `ref` = (source, index), baselineBounceWords), each scattering vertex contributing scale * f
// (f_p, or f_s |cos| on a surface), every segment its transmittance, and the last vertex its emission or the light
// sample (light, lightU of r). A sample whose path cannot be followed in this domain (a vertex behind a surface or
// in empty space, a direction below a surface) has F = 0.
vec3 baselineContribution(BaselineReservoir r, uvec2 ref, Ray cam, BaselineTr m, inout uint truncations) {
    vec3 F = vec3(1.0), scale, E;
    float logF = 0.0;
    ScatterVertex v;
    bool scatters;
    if (!baselineArrive(cam, r.depth, true, m, F, v, scale, E, scatters, truncations)) return vec3(0.0);
    uint k = baselineExtraBounces(r);
    for (uint j = 1u; j <= k; ++j) {
        if (!scatters || F == vec3(0.0)) return vec3(0.0);
        BaselineBounce b = baselineBounceOf(baselineBounceWords(ref.x, ref.y, j));
        vec3 f = scatterEval(v, b.dir);
        if (f == vec3(0.0)) return vec3(0.0);
        F *= scale * f;
        Ray ray = makeRay(scatterRayOrigin(v, b.dir), b.dir, 0.0, kInf);
        if (!baselineArrive(ray, b.dist, false, m, F, v, scale, E, scatters, truncations)) return vec3(0.0);
        baselineRenormalize(F, logF);
    }
    if (r.light == kBaselineSelfEmission) {
        F *= E;
    } else {
        if (!scatters || F == vec3(0.0)) return vec3(0.0);
        F *= scale * baselineLightTerm(v, r.light, r.lightU, m, truncations);
    }
    return F == vec3(0.0) ? F : F * exp(logF - r.logScale);
}

float baselineTarget(vec3 F) { return luminance(F); }

#endif
