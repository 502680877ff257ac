#version 460
// GBuffer kernel: one primary ray per pixel through the BVH; the surface attributes of the closest hit, and the
// motion vector from the previous frame's view-projection. The motion vector reprojects what the pixel sees: where
// the primary ray's transmittance through the medium falls to one half when it does before the surface (or before
// leaving the medium on a miss), else the surface hit, else a point far along the ray (the environment moves with
// the camera's rotation only). Temporal reuse of both ReSTIR methods reads it. posW's w on a miss says whether the
// camera ray crosses a medium (gbuffer.glsl): with pc.densityBackground, whether the rays through the pixel's centre
// and corners meet a surface or a non-zero density of any volume (the pixel's footprint, as far as five rays see it;
// each corner traced once per workgroup and shared by its four pixels); else whether the centre's ray meets any
// volume's bounds. With the pass's background cache (GBuffer.h) a frame in which nothing the test sees changed
// reads the last traced answers instead.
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
// collision. Majorant cells of zero are skipped; inside the others a regular walk over the trilinear density's dual
// cells finds whether it is zero along the ray (zero wherever it is, a nearest or stochastic lookup is zero too):
// from the majorant's occupancy bits where the volume has them (a piece of positive length through a dual cell with
// a corner above 0 has a positive integral, MajorantGrid.h), else by integrating each piece from the grid (Simpson's
// rule, exact; 8 grid lookups per cell, which made this test more than a path of the path tracer per frame on the
// playing explosion). A walk its guard or the driver's loop limit ends counts as a medium, so the answer errs only
// toward "medium".
bool noDensityAlong(Ray ray) {
    for (uint v = 0u; v < gScene.volumeCount; ++v) {
        SceneVolume vol = sceneVolume(v);
        // Without the bits (VolumeLoadOptions::occupancyBits off: GBufferTest's reference) the grid is integrated.
        bool bits = vol.params.occupancyOffset != kVolumeNoOccupancy;
        MajorantOccupancy occ;
        if (bits) occ = majorantOccupancy(vol);
        MajorantDDA it = majorantDDABegin(v, ray);
        float t0, t1, mu_bar;
        int cells = 0;
        for (; cells < kMaxMajorantSteps && majorantNextSegment(it, t0, t1, mu_bar); ++cells) {
            if (!(mu_bar > 0.0)) continue;
            RegularWalk w;
            if (!regularWalkBegin(regularFullResolution(v, true), makeRay(ray.o, ray.d, t0, t1), w)) continue;
            float a, b, tau;
            ivec3 c;
            if (bits) {
                for (uint i = 0u; i < kMaxRegularTrilinearSteps && regularNextCell(w, c, a, b); ++i)
                    if (b > a && majorantDualCellOccupied(occ, c)) return false;
            } else {
                for (uint i = 0u; i < kMaxRegularTrilinearSteps && regularNextPiece(w, a, b, tau); ++i)
                    if (tau > 0.0) return false;
            }
            if (!regularWalkDone(w)) return false;
        }
        if (it.running) return false;
    }
    return true;
}

// True when the ray through pixel corner c (output pixel coordinates: corner (x, y) is pixel (x, y)'s top-left one)
// hits no surface and crosses no non-zero density.
bool cornerIsClear(CameraGpuData cam, uvec2 c, vec2 scale) {
    Ray r = cameraRay(cam, vec2(c) * scale);
    return !bvhAnyHit(r) && noDensityAlong(r);
}

// A corner's ray is shared by four pixels: each workgroup of 8 x 8 pixels traces its 9 x 9 corners once, into
// shared memory (about 1.3 rays per pixel instead of four), and only when one of its pixels missed every surface.
const uint kGroup = 8u, kCorners = (kGroup + 1u) * (kGroup + 1u);
shared uint sCornerClear[kCorners];
shared uint sAnyMiss;

// Previous minus current pixel position of world point x, in output pixels (0 when it was behind the previous
// camera); `scale`: camera pixels per output pixel (main).
vec2 motionOf(CameraGpuData cam, vec3 x, vec2 pixel, vec2 scale) {
    float w;
    vec2 prev = cameraProjectToPixel(cam.prevViewProj, x, cam.resolution, w) / scale;
    return w > 0.0 ? prev - pixel : vec2(0.0);
}

layout(local_size_x = kGroup, local_size_y = kGroup) in;
layout(binding = 0, rgba32f) uniform writeonly image2D gPosW;
layout(binding = 1, rgba32f) uniform writeonly image2D gNormalW;
layout(binding = 2, rgba32f) uniform writeonly image2D gFaceNormalW;
layout(binding = 3, rgba32f) uniform writeonly image2D gViewW;
layout(binding = 4, r32ui) uniform writeonly uimage2D gMaterialId;
layout(binding = 5, rg32f) uniform writeonly image2D gMotion;
// The pass's background cache (GBuffer.h): per pixel, 1 where a miss is not background. pc.backgroundCache 1:
// trace the test and write the answers; 2: read them (nothing the test sees changed since they were written).
layout(binding = 6, std430) buffer BackgroundFlags { uint flags[]; } gBackgroundFlags;
layout(push_constant) uniform Push { uvec2 size; uint jitter; uint densityBackground; uint backgroundCache; } pc;

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    bool inside = all(lessThan(p, pc.size));
    if (gl_LocalInvocationIndex == 0u) sAnyMiss = 0u;
    barrier();
    CameraGpuData cam = gScene.camera;
    // The output can be smaller than the camera's resolution (the editor's render scale): output position q is
    // camera position q * scale, as the path sampler's camera rays take it (pathCameraRayOf).
    vec2 scale = cam.resolution / vec2(pc.size);
    Ray ray = cameraRay(cam, (vec2(p) + 0.5 + (pc.jitter != 0u ? cam.jitter : vec2(0.0))) * scale);
    TriangleHit hit;
    bool onSurface = inside && bvhClosestHit(ray, hit);
    if (inside && !onSurface) atomicOr(sAnyMiss, 1u);
    barrier();
    // Background test (pc.densityBackground): the group's corners, where one of its pixels needs them.
    if (pc.densityBackground != 0u && pc.backgroundCache != 2u && sAnyMiss != 0u)
        for (uint i = gl_LocalInvocationIndex; i < kCorners; i += kGroup * kGroup)
            sCornerClear[i] = cornerIsClear(cam, gl_WorkGroupID.xy * kGroup + uvec2(i % (kGroup + 1u), i / (kGroup + 1u)),
                                            scale) ? 1u : 0u;
    barrier();
    if (!inside) return;
    vec2 pixel = vec2(p) + 0.5;
    ivec2 ip = ivec2(p);
    imageStore(gViewW, ip, vec4(-ray.d, 0.0));

    Ray mediumRay = ray;
    if (onSurface) mediumRay.tMax = hit.t;
    if (onSurface) {
        float tMedium = medianMediumDepth(mediumRay);
        SurfaceHit s = surfaceAt(ray, hit);
        imageStore(gPosW, ip, vec4(s.position, s.t));
        imageStore(gNormalW, ip, vec4(s.shadingNormal, 0.0));
        imageStore(gFaceNormalW, ip, vec4(s.geometricNormal, 0.0));
        imageStore(gMaterialId, ip, uvec4(s.material));
        vec3 seen = isinf(tMedium) ? s.position : ray.o + tMedium * ray.d;
        imageStore(gMotion, ip, vec4(motionOf(cam, seen, pixel, scale), 0.0, 0.0));
    } else {
        // Background: no path through the pixel can meet anything but the environment, as far as the rays through
        // its four corners and its centre (known to miss every surface) tell. Conservative where a driver's loop
        // limit ends a walk early (then not background).
        uvec2 l = gl_LocalInvocationID.xy;
        uint corner = l.y * (kGroup + 1u) + l.x;
        bool cornersClear = sCornerClear[corner] != 0u && sCornerClear[corner + 1u] != 0u &&
                            sCornerClear[corner + kGroup + 1u] != 0u && sCornerClear[corner + kGroup + 2u] != 0u;
        uint flag = uint(p.y) * pc.size.x + uint(p.x);
        bool throughMedium;
        if (pc.backgroundCache == 2u) {
            throughMedium = gBackgroundFlags.flags[flag] != 0u;
        } else {
            throughMedium = pc.densityBackground != 0u ? !(cornersClear && noDensityAlong(ray)) : rayMeetsVolumeBounds(ray);
            if (pc.backgroundCache == 1u) gBackgroundFlags.flags[flag] = throughMedium ? 1u : 0u;
        }
        imageStore(gPosW, ip, vec4(0.0, 0.0, 0.0, throughMedium ? kGBufferMissNotBackground : kGBufferBackground));
        // A density-tested background pixel's centre ray crosses no dual cell with a corner above 0, so the nearest
        // density (one of those corners) is 0 along it too and its median depth is kInf: no walk needed.
        float tMedium = pc.densityBackground != 0u && !throughMedium ? kInf : medianMediumDepth(mediumRay);
        imageStore(gNormalW, ip, vec4(0.0));
        imageStore(gFaceNormalW, ip, vec4(0.0));
        imageStore(gMaterialId, ip, uvec4(0xffffffffu));
        // A miss seen through no dense medium moves with the camera's rotation only: a point far along the ray.
        vec3 seen = isinf(tMedium) ? cam.position + ray.d * 1.0e4 : ray.o + tMedium * ray.d;
        imageStore(gMotion, ip, vec4(motionOf(cam, seen, pixel, scale), 0.0, 0.0));
    }
}
