#version 460
// PathTracer kernel: null-scattering volumetric path tracing (ALGORITHMS.md section 2; pbrt-v4 VolPathIntegrator
// with grey extinction, so r_u and r_l are scalars). One thread per pixel and one path per dispatch: the host
// dispatches `spp` times (pc.sampleIndex), the first writes path / spp, the others add theirs. One path per
// invocation because lavapipe (gallivm) silently ends a top-level loop after 65535 iterations of everything
// nested in it: a per-pixel sample loop around the tracking loops would cut paths short and bias the mean.
// Non-finite path contributions are dropped and counted in gStats.
#include "camera.glsl"
#include "directLighting.glsl"
#include "pathStreams.glsl"
#include "scene/Surface.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba32f) uniform image2D gOutput;
// [0] discarded (non-finite) paths, [1] majorant violations, [2] paths traced, [3] tentative collisions (low 32
// bits, camera/scatter segments and shadow rays).
layout(set = 0, binding = 1, std430) buffer Stats { uint counters[4]; } gStats;
layout(push_constant) uniform Push {
    uvec2 size;
    uint frame;
    uint seed;
    uint spp;
    uint sampleIndex;  // this dispatch's path index in [0, spp)
    uint maxBounces;
    uint misMode;      // kMisNee, kMisPhase, kMisBoth
    uint quadLights;   // light-list entries to scan for quad lights
    uint regular;      // 1: regular tracking (voxel DDA, nearest density) instead of delta / ratio tracking
} pc;

// The state of one path (Mitsuba style: the loop body updates it).
struct PathState {
    vec3 L;          // radiance gathered so far
    vec3 beta;       // throughput
    float r_u;       // unidirectional pdf, rescaled (1 with grey extinction)
    float r_l;       // light-strategy pdf relative to r_u, since the last scattering vertex
    vec3 prevX;      // last scattering vertex (for the light pdf of an emitter hit)
    uint depth;      // scattering vertices so far
    uint violations;
    uint collisions;
};

// Russian roulette on max(beta) after the second scattering vertex (never on the first).
bool russianRoulette(inout PathState s, inout Rng vrng) {
    float u = rngNext(vrng);
    float m = maxComponent(s.beta / s.r_u);
    if (s.depth < 2u || m >= 1.0) return true;
    float q = max(0.0, 1.0 - m);
    if (u < q) return false;
    s.beta /= 1.0 - q;
    return true;
}

// Scatters at v: NEE, then the next direction. Returns false when the path ends there.
bool scatterAt(inout PathState s, ScatterVertex v, Rng path, uint segment, inout Ray ray) {
    if (s.depth++ >= pc.maxBounces) return false;
    Rng vrng = vertexStream(path, segment);
    uint shadowCollisions;
    s.L += s.beta * sampleDirectLight(v, pc.misMode, pc.quadLights, pc.regular != 0u, vrng, shadowStream(path, segment), shadowCollisions);
    s.collisions += shadowCollisions;
    vec3 wi, weight;
    float pdf;
    if (!scatterSample(v, vec3(rngNext(vrng), rngNext2(vrng)), wi, pdf, weight)) return false;
    s.beta *= weight;
    s.r_l = s.r_u / pdf;
    s.prevX = v.x;
    if (!russianRoulette(s, vrng)) return false;
    ray = makeRay(scatterRayOrigin(v, wi), wi, 0.0, kInf);
    return true;
}

vec3 tracePath(uvec2 pixel, uint sampleIndex, inout PathState s) {
    Rng path = pathStream(pixel, pc.frame, sampleIndex, pc.seed);
    Rng cam = cameraStream(path);
    // The camera's resolution may differ from the output's: scale continuous pixel coordinates.
    vec2 film = (vec2(pixel) + rngNext2(cam)) * gScene.camera.resolution / vec2(pc.size);
    Ray ray = cameraRay(gScene.camera, film);
    s.L = vec3(0.0), s.beta = vec3(1.0), s.r_u = 1.0, s.r_l = 1.0, s.prevX = ray.o, s.depth = 0u;

    for (uint segment = 0u; segment < 4096u; ++segment) {
        // Closest surface or quad light: the segment ends there.
        TriangleHit hit;
        bool onSurface = bvhClosestHit(ray, hit);
        Ray toHit = ray;
        toHit.tMax = onSurface ? hit.t : kInf;
        uint quad;
        float tQuad = quadLightsIntersect(toHit, pc.quadLights, quad);
        bool onQuad = !isinf(tQuad);
        if (onQuad) toHit.tMax = tQuad, onSurface = false;

        // Delta (or regular) tracking through the medium: emission at tentative collisions, then absorb / scatter /
        // pass.
        if (gScene.volumeCount > 0u) {
            Rng srng = segmentStream(path, segment);
            DeltaTrackResult d = pc.regular != 0u ? regularTrack(0u, toHit, srng) : deltaTrack(0u, toHit, srng);
            s.collisions += d.collisions;
            s.violations += d.majorantViolations;
            if (s.depth < pc.maxBounces) s.L += s.beta * d.emission / s.r_u;
            if (d.event == kTrackAbsorbed) break;
            if (d.event == kTrackScattered) {
                s.beta *= d.scatterWeight;
                ScatterVertex v = mediumVertex(ray.o + d.t * ray.d, ray.d, sceneVolume(0u).params.anisotropy);
                if (!scatterAt(s, v, path, segment, ray)) break;
                continue;
            }
            s.r_l *= d.r_l_scale;
        }
        bool direct = s.depth == 0u;

        // A quad light: its radiance (with MIS), and the path ends (quads are opaque).
        if (onQuad) {
            PackedLight l = gSceneLights.lights[quad];
            vec3 p = ray.o + tQuad * ray.d, n = normalize(cross(l.e1, l.e2));
            vec3 Le = areaLightRadiance(l, n, -ray.d);
            float p_l = lightChoicePdf(quad, s.prevX, p, n, ray.d);
            s.L += s.beta * Le * emitterHitWeight(pc.misMode, direct, p_l, s.r_u, s.r_l);
            break;
        }

        // Escaped: the environment (with MIS).
        if (!onSurface) {
            vec3 Le = envEval(ray.d);
            float p_l = lightChoicePdf(gScene.environmentLight, s.prevX, vec3(0.0), vec3(0.0), ray.d);
            s.L += s.beta * Le * emitterHitWeight(pc.misMode, direct, p_l, s.r_u, s.r_l);
            break;
        }

        // A surface: emission of emissive triangles (with MIS), then scatter by the BSDF.
        SurfaceHit sh = surfaceAt(ray, hit);
        Material m = sceneMaterial(sh.material);
        uint li = triangleLightIndex(sh.triangle);
        if (li != 0xffffffffu) {
            PackedLight l = gSceneLights.lights[li];
            vec3 n = normalize(cross(l.e1, l.e2));
            vec3 Le = areaLightRadiance(l, n, -ray.d);
            float p_l = lightChoicePdf(li, s.prevX, sh.position, n, ray.d);
            s.L += s.beta * Le * emitterHitWeight(pc.misMode, direct, p_l, s.r_u, s.r_l);
        } else if (maxComponent(m.emission) > 0.0) {
            s.L += s.beta * m.emission / s.r_u;  // emissive but not in the light list: no strategy to weigh
        }
        ScatterVertex v = surfaceVertex(sh.position, ray.d, sh.shadingNormal, sh.geometricNormal, m);
        if (!scatterAt(s, v, path, segment, ray)) break;
    }
    return s.L;
}

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (any(greaterThanEqual(p, pc.size))) return;
    PathState s;
    s.violations = 0u, s.collisions = 0u;
    vec3 L = tracePath(p, pc.sampleIndex, s);
    // Never let NaN or Inf reach an accumulation buffer: drop the path and count it.
    bool finite = isFiniteVec(L);
    if (!finite) {
        L = vec3(0.0);
        atomicAdd(gStats.counters[0], 1u);
    }
    if (s.violations > 0u) atomicAdd(gStats.counters[1], s.violations);
    atomicAdd(gStats.counters[2], 1u);
    atomicAdd(gStats.counters[3], s.collisions);
    vec3 mean = L / float(max(pc.spp, 1u));
    if (pc.sampleIndex > 0u) mean += imageLoad(gOutput, ivec2(p)).rgb;
    imageStore(gOutput, ivec2(p), vec4(mean, 1.0));
}
