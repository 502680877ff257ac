#version 460
// GBuffer kernel: one primary ray per pixel through the BVH; the surface attributes of the closest hit, and the
// motion vector from the previous frame's view-projection.
#include "camera.glsl"
#include "scene/Surface.glsl"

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
    if (bvhClosestHit(ray, hit)) {
        SurfaceHit s = surfaceAt(ray, hit);
        imageStore(gPosW, ip, vec4(s.position, s.t));
        imageStore(gNormalW, ip, vec4(s.shadingNormal, 0.0));
        imageStore(gFaceNormalW, ip, vec4(s.geometricNormal, 0.0));
        imageStore(gMaterialId, ip, uvec4(s.material));
        float w;
        vec2 prev = cameraProjectToPixel(cam.prevViewProj, s.position, cam.resolution, w);
        imageStore(gMotion, ip, vec4(w > 0.0 ? prev - pixel : vec2(0.0), 0.0, 0.0));
    } else {
        imageStore(gPosW, ip, vec4(0.0, 0.0, 0.0, -1.0));
        imageStore(gNormalW, ip, vec4(0.0));
        imageStore(gFaceNormalW, ip, vec4(0.0));
        imageStore(gMaterialId, ip, uvec4(0xffffffffu));
        // A miss moves with the camera's rotation only: reproject a point far along the ray.
        float w;
        vec2 prev = cameraProjectToPixel(cam.prevViewProj, cam.position + ray.d * 1.0e4, cam.resolution, w);
        imageStore(gMotion, ip, vec4(w > 0.0 ? prev - pixel : vec2(0.0), 0.0, 0.0));
    }
}
