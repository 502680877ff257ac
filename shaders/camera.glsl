// camera: primary rays and projections from CameraGpuData (framework/scene/Camera.h), matching Camera::primaryRay:
// pixel (0,0) is the top-left corner, the image spans [0, W] x [0, H].
#ifndef GHOST_CAMERA_GLSL
#define GHOST_CAMERA_GLSL

#include "ray.glsl"
#include "scene/SceneTypes.glsl"

// The ray through continuous pixel coordinates (jitter not included).
Ray cameraRay(CameraGpuData cam, vec2 pixel) {
    vec2 ndc = 2.0 * pixel / cam.resolution - 1.0;
    vec3 d = cam.forward + cam.right * (ndc.x * cam.tanHalfFovY * cam.aspect) - cam.up * (ndc.y * cam.tanHalfFovY);
    return makeRay(cam.position, normalize(d), 0.0, 1.0 / 0.0);
}

// The ray through continuous pixel coordinates with the previous frame's camera (ReSTIR's temporal MIS).
Ray cameraRayPrevious(CameraGpuData cam, vec2 pixel) {
    vec2 ndc = 2.0 * pixel / cam.resolution - 1.0;
    vec3 d = cam.prevForward + cam.prevRight * (ndc.x * cam.prevTanHalfFovY * cam.prevAspect) -
             cam.prevUp * (ndc.y * cam.prevTanHalfFovY);
    return makeRay(cam.prevPosition, normalize(d), 0.0, 1.0 / 0.0);
}

// The primary ray through the centre of a pixel, optionally offset by this frame's sub-pixel jitter.
Ray cameraPrimaryRay(CameraGpuData cam, uvec2 pixel, bool jitter) {
    return cameraRay(cam, vec2(pixel) + 0.5 + (jitter ? cam.jitter : vec2(0.0)));
}

// Continuous pixel coordinates of a world point under a view-projection (current or previous); for motion
// vectors: cameraProjectToPixel(cam.prevViewProj, p, cam.resolution) - current pixel. Behind the camera: w <= 0.
vec2 cameraProjectToPixel(mat4 viewProj, vec3 p, vec2 resolution, out float w) {
    vec4 clip = viewProj * vec4(p, 1.0);
    w = clip.w;
    vec2 ndc = clip.xy / clip.w;  // clip y points down already (Vulkan): pixel y = (ndc.y + 1) / 2 * H
    return (ndc * 0.5 + 0.5) * resolution;
}

#endif
