#version 460
// SceneDebug kernel: BVH primary hit shaded by albedo (headlight + sky term, plus emission), volumes ray marched
// front to back at fixed steps (skipping cells whose majorant is 0) with a short shadow march toward a fixed
// light from above, over the environment.
#include "camera.glsl"
#include "envmap.glsl"
#include "scene/Surface.glsl"
#include "volume/MajorantDDA.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba32f) uniform writeonly image2D gOutput;
const vec3 kLightDir = vec3(0.27, 0.93, 0.24);  // normalized (0.3, 1, 0.25): the debug light, from above
const uint kShadowSteps = 6u;

layout(push_constant) uniform Push { uvec2 size; float exposure; uint steps; float volumeLight; float surfaceLight; } pc;

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (any(greaterThanEqual(p, pc.size))) return;
    // The camera's resolution may differ from the output's (e.g. a compile at another size): scale.
    Ray ray = cameraRay(gScene.camera, (vec2(p) + 0.5) * gScene.camera.resolution / vec2(pc.size));

    // Surfaces or the environment behind everything.
    vec3 background;
    float tSurface = 1.0 / 0.0;
    TriangleHit hit;
    if (bvhClosestHit(ray, hit)) {
        SurfaceHit s = surfaceAt(ray, hit);
        Material m = sceneMaterial(s.material);
        float head = max(dot(s.shadingNormal, -ray.d), 0.0), sky = 0.5 + 0.5 * s.shadingNormal.y;
        background = m.baseColor * pc.surfaceLight * (0.1 + 0.6 * head + 0.3 * sky) + m.emission;
        tSurface = hit.t;
    } else {
        background = envEval(ray.d);
    }

    // Volumes: each over its own interval, composited front to back through one transmittance.
    vec3 L = vec3(0.0);
    float T = 1.0;
    for (uint v = 0u; v < gScene.volumeCount; ++v) {
        SceneVolume vol = sceneVolume(v);
        float t0, t1;
        Ray clipped = ray;
        clipped.tMax = tSurface;
        if (!volumeClipRay(vol, clipped, t0, t1)) continue;
        float dt = (t1 - t0) / float(pc.steps);
        float shadowStep = length(vol.params.boundsMax - vol.params.boundsMin) / float(4u * kShadowSteps);
        for (uint k = 0u; k < pc.steps && T > 1e-3; ++k) {
            vec3 x = ray.o + (t0 + (float(k) + 0.5) * dt) * ray.d;
            if (majorantAt(v, x) <= 0.0) continue;  // empty cell: nothing to look up
            float sigma_t = volumeSigmaT(vol, x);
            if (!(sigma_t > 0.0)) continue;
            // Source per unit extinction: scattered light (a fixed white light from above, self-shadowed by a
            // short march, plus a little of the environment's mean) and emission (sigma_a Le / sigma_t).
            float tau = 0.0;
            for (uint j = 1u; j <= kShadowSteps; ++j) tau += volumeSigmaT(vol, x + (float(j) * shadowStep) * kLightDir);
            vec3 albedo = vol.params.albedo;
            vec3 source = albedo * (0.3 * gScene.envAverage + vec3(pc.volumeLight * exp(-tau * shadowStep))) +
                          (1.0 - albedo) * volumeEmission(vol, x);
            float Ts = exp(-sigma_t * dt);
            L += T * (1.0 - Ts) * source;
            T *= Ts;
        }
    }
    vec3 color = pc.exposure * (L + T * background);
    if (!isFiniteVec(color)) color = vec3(0.0);  // never write NaN or Inf
    imageStore(gOutput, ivec2(p), vec4(color, 1.0));
}
