// BaselineTarget: the path contribution F of a Baseline sample (restir/BaselineReservoir.glsl) in a domain, with the
// transmittance of one stage (ALGORITHMS.md section 3, docs/baseline-notes.md section 2): T~ (ray marching on a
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
    ScatterVertex vertex;  // the surface vertex (surface only)
};

BaselineRayEnd baselineRayEnd(Ray ray) {
    BaselineRayEnd e;
    e.t = kInf, e.surface = false, e.emission = vec3(0.0), e.vertex = mediumVertex(vec3(0.0), ray.d, 0.0);
    TriangleHit hit;
    bool onSurface;
    uint quad;
    float t = closestSurfaceOrQuad(ray, hit, onSurface, quad);
    if (quad != 0xffffffffu) {  // quads are opaque emitters
        PackedLight l = gSceneLights.lights[quad];
        e.t = t, e.emission = areaLightRadiance(l, normalize(cross(l.e1, l.e2)), -ray.d);
        return e;
    }
    if (!onSurface) {
        e.emission = envEval(ray.d);
        return e;
    }
    SurfaceHit sh = surfaceAt(ray, hit);
    Material m = sceneMaterial(sh.material);
    uint li = triangleLightIndex(sh.triangle);
    if (li != 0xffffffffu) {
        PackedLight l = gSceneLights.lights[li];
        e.emission = areaLightRadiance(l, normalize(cross(l.e1, l.e2)), -ray.d);
    } else {
        e.emission = m.emission;
    }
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

// F of a sample (depth, light, lightU of r) in the domain with camera ray `cam` and transmittance m.
vec3 baselineContribution(BaselineReservoir r, Ray cam, BaselineTr m, inout uint truncations) {
    BaselineRayEnd e = baselineRayEnd(cam);
    Ray seg = cam;
    if (baselineHasVertex(r)) {
        // A volume vertex: it must lie before this domain's surface, in the medium.
        if (!(r.depth < e.t) || gScene.volumeCount == 0u) return vec3(0.0);
        vec3 x = cam.o + r.depth * cam.d;
        float sigma_t = baselineSigmaT(x, m.copy);
        if (!(sigma_t > 0.0)) return vec3(0.0);
        SceneVolume vol = sceneVolume(0u);
        vec3 albedo = vol.params.albedo;
        seg.tMax = r.depth;
        vec3 F;
        if (r.light == kBaselineSelfEmission) {
            F = (1.0 - albedo) * sigma_t * volumeEmission(vol, x);
        } else {
            F = albedo * sigma_t * baselineLightTerm(mediumVertex(x, cam.d, vol.params.anisotropy), r.light, r.lightU, m, truncations);
        }
        if (F == vec3(0.0)) return F;
        return F * baselineTransmittance(m, seg, truncations);
    }
    // The camera ray's end.
    vec3 F;
    if (r.light == kBaselineSelfEmission) F = e.emission;
    else F = e.surface ? baselineLightTerm(e.vertex, r.light, r.lightU, m, truncations) : vec3(0.0);
    if (F == vec3(0.0)) return F;
    seg.tMax = e.t;
    return F * baselineTransmittance(m, seg, truncations);
}

float baselineTarget(vec3 F) { return luminance(F); }

#endif
