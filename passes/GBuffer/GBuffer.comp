#version 460
// GBuffer kernel: one primary ray per pixel through the BVH; the surface attributes of the closest hit, and the
// motion vector from the previous frame's view-projection. The motion vector reprojects what the pixel sees: where
// the primary ray's transmittance through the medium falls to one half when it does before the surface (or before
// leaving the medium on a miss), else the surface hit, else a point far along the ray (the environment moves with
// the camera's rotation only). Temporal reuse of both ReSTIR methods reads it.
#include "camera.glsl"
#include "scene/Surface.glsl"
#include "volume/RegularTracking.glsl"

// The distance along `ray` (up to ray.tMax) where the transmittance of volume 0 (the medium the path sampler
// tracks) falls to one half: the median depth of the first real collision; kInf when it stays above one half.
// Regular tracking on the nearest full-resolution density: deterministic, so the motion field does not flicker.
float medianMediumDepth(Ray ray) {
    const float kTauHalf = 0.69314718;  // ln 2
    RegularWalk w;
    if (gScene.volumeCount == 0u || !regularWalkBegin(0u, ray, w)) return kInf;
    float tau = 0.0, t0, t1, sigma_t;
    for (uint i = 0u; i < kMaxRegularSteps && regularNextVoxel(w, t0, t1, sigma_t); ++i) {
        float dtau = sigma_t * (t1 - t0);
        if (tau + dtau >= kTauHalf) return t0 + (kTauHalf - tau) / sigma_t;
        tau += dtau;
    }
    return kInf;
}

// Previous minus current pixel position of world point x (0 when it was behind the previous camera).
vec2 motionOf(CameraGpuData cam, vec3 x, vec2 pixel) {
    float w;
    vec2 prev = cameraProjectToPixel(cam.prevViewProj, x, cam.resolution, w);
    return w > 0.0 ? prev - pixel : vec2(0.0);
}

layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0, rgba32f) uniform writeonly image2D gPosW;
layout(binding = 1, rgba32f) uniform writeonly image2D gNormalW;
layout(binding = 2, rgba32f) uniform writeonly image2D gFaceNormalW;
layout(binding = 3, rgba32f) uniform writeonly image2D gViewW;
layout(binding = 4, r32ui) uniform writeonly uimage2D gMaterialId;
layout(binding = 5, rg32f) uniform writeonly image2D gMotion;
layout(push_constant) uniform Push { uvec2 size; uint jitter; } pc;

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (any(greaterThanEqual(p, pc.size))) return;
    CameraGpuData cam = gScene.camera;
    Ray ray = cameraPrimaryRay(cam, p, pc.jitter != 0u);
    vec2 pixel = vec2(p) + 0.5;
    ivec2 ip = ivec2(p);
    imageStore(gViewW, ip, vec4(-ray.d, 0.0));

    TriangleHit hit;
    bool onSurface = bvhClosestHit(ray, hit);
    Ray mediumRay = ray;
    if (onSurface) mediumRay.tMax = hit.t;
    float tMedium = medianMediumDepth(mediumRay);
    if (onSurface) {
        SurfaceHit s = surfaceAt(ray, hit);
        imageStore(gPosW, ip, vec4(s.position, s.t));
        imageStore(gNormalW, ip, vec4(s.shadingNormal, 0.0));
        imageStore(gFaceNormalW, ip, vec4(s.geometricNormal, 0.0));
        imageStore(gMaterialId, ip, uvec4(s.material));
        vec3 seen = isinf(tMedium) ? s.position : ray.o + tMedium * ray.d;
        imageStore(gMotion, ip, vec4(motionOf(cam, seen, pixel), 0.0, 0.0));
    } else {
        imageStore(gPosW, ip, vec4(0.0, 0.0, 0.0, -1.0));
        imageStore(gNormalW, ip, vec4(0.0));
        imageStore(gFaceNormalW, ip, vec4(0.0));
        imageStore(gMaterialId, ip, uvec4(0xffffffffu));
        // A miss seen through no dense medium moves with the camera's rotation only: a point far along the ray.
        vec3 seen = isinf(tMedium) ? cam.position + ray.d * 1.0e4 : ray.o + tMedium * ray.d;
        imageStore(gMotion, ip, vec4(motionOf(cam, seen, pixel), 0.0, 0.0));
    }
}
