#version 460
// GBuffer kernel: one primary ray per pixel through the BVH; the surface attributes of the closest hit, and the
// motion vector from the previous frame's view-projection. The motion vector reprojects what the pixel sees: where
// the primary ray's transmittance through the medium falls to one half when it does before the surface (or before
// leaving the medium on a miss), else the surface hit, else a point far along the ray (the environment moves with
// the camera's rotation only). Temporal reuse of both ReSTIR methods reads it. posW's w on a miss says whether the
// camera ray crosses a medium (gbuffer.glsl): with pc.densityBackground, whether the rays through the pixel's centre
// and corners meet a surface or a non-zero density of any volume (the pixel's footprint, as far as five rays see it);
// else whether the centre's ray meets any volume's bounds.
#include "camera.glsl"
#include "gbuffer.glsl"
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

// True when the density tracking sees is zero all along `ray` in every volume: no path along this ray has a real
// collision. Majorant cells of zero are skipped; inside the others a regular walk integrates the trilinear density
// exactly (zero wherever it is, a nearest or stochastic lookup is zero too). A walk its guard or the driver's loop
// limit ends counts as a medium, so the answer errs only toward "medium".
bool noDensityAlong(Ray ray) {
    for (uint v = 0u; v < gScene.volumeCount; ++v) {
        MajorantDDA it = majorantDDABegin(v, ray);
        float t0, t1, mu_bar;
        int cells = 0;
        for (; cells < kMaxMajorantSteps && majorantNextSegment(it, t0, t1, mu_bar); ++cells) {
            if (!(mu_bar > 0.0)) continue;
            RegularWalk w;
            if (!regularWalkBegin(regularFullResolution(v, true), makeRay(ray.o, ray.d, t0, t1), w)) continue;
            float a, b, tau;
            for (uint i = 0u; i < kMaxRegularTrilinearSteps && regularNextPiece(w, a, b, tau); ++i)
                if (tau > 0.0) return false;
            if (!regularWalkDone(w)) return false;
        }
        if (it.running) return false;
    }
    return true;
}

// True when no path through pixel p can meet anything but the environment, as far as the rays through its centre
// (`centre`, known to miss every surface) and its four corners tell: none hits a surface or crosses a non-zero
// density. Conservative where a driver's loop limit ends the loop early (then not background).
bool pixelSeesOnlyEnvironment(CameraGpuData cam, uvec2 p, Ray centre, vec2 scale) {
    uint clear = 0u;
    for (uint k = 0u; k < 5u; ++k) {
        Ray r = k == 0u ? centre
                        : cameraRay(cam, (vec2(p) + vec2(float((k - 1u) & 1u), float((k - 1u) >> 1u))) * scale);
        if (k > 0u && bvhAnyHit(r)) break;
        if (!noDensityAlong(r)) break;
        ++clear;
    }
    return clear == 5u;
}

// Previous minus current pixel position of world point x, in output pixels (0 when it was behind the previous
// camera); `scale`: camera pixels per output pixel (main).
vec2 motionOf(CameraGpuData cam, vec3 x, vec2 pixel, vec2 scale) {
    float w;
    vec2 prev = cameraProjectToPixel(cam.prevViewProj, x, cam.resolution, w) / scale;
    return w > 0.0 ? prev - pixel : vec2(0.0);
}

layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0, rgba32f) uniform writeonly image2D gPosW;
layout(binding = 1, rgba32f) uniform writeonly image2D gNormalW;
layout(binding = 2, rgba32f) uniform writeonly image2D gFaceNormalW;
layout(binding = 3, rgba32f) uniform writeonly image2D gViewW;
layout(binding = 4, r32ui) uniform writeonly uimage2D gMaterialId;
layout(binding = 5, rg32f) uniform writeonly image2D gMotion;
layout(push_constant) uniform Push { uvec2 size; uint jitter; uint densityBackground; } pc;

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (any(greaterThanEqual(p, pc.size))) return;
    CameraGpuData cam = gScene.camera;
    // The output can be smaller than the camera's resolution (the editor's render scale): output position q is
    // camera position q * scale, as the path sampler's camera rays take it (pathCameraRayOf).
    vec2 scale = cam.resolution / vec2(pc.size);
    Ray ray = cameraRay(cam, (vec2(p) + 0.5 + (pc.jitter != 0u ? cam.jitter : vec2(0.0))) * scale);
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
        imageStore(gMotion, ip, vec4(motionOf(cam, seen, pixel, scale), 0.0, 0.0));
    } else {
        bool throughMedium = pc.densityBackground != 0u ? !pixelSeesOnlyEnvironment(cam, p, ray, scale) : rayMeetsVolumeBounds(ray);
        imageStore(gPosW, ip, vec4(0.0, 0.0, 0.0, throughMedium ? kGBufferMissNotBackground : kGBufferBackground));
        imageStore(gNormalW, ip, vec4(0.0));
        imageStore(gFaceNormalW, ip, vec4(0.0));
        imageStore(gMaterialId, ip, uvec4(0xffffffffu));
        // A miss seen through no dense medium moves with the camera's rotation only: a point far along the ray.
        vec3 seen = isinf(tMedium) ? cam.position + ray.d * 1.0e4 : ray.o + tMedium * ray.d;
        imageStore(gMotion, ip, vec4(motionOf(cam, seen, pixel, scale), 0.0, 0.0));
    }
}
