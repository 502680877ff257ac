#version 460
// CameraLights: primary ray directions at given pixel positions; light index and pmf for a uniform; a sample on
// that light from a reference point with its pdf and lightPdf of the sampled point.
#include "camera.glsl"
#include "lights.glsl"

layout(local_size_x = 64) in;
layout(set = 0, binding = 0, std430) readonly buffer In { vec4 items[]; } gIn;  // pixel.xy, u, unused; ref.xyz, u2
layout(set = 0, binding = 1, std430) writeonly buffer Out { vec4 values[]; } gOut;  // 4 per item
layout(push_constant) uniform Push { uint count; } pc;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= pc.count) return;
    vec4 a = gIn.items[2u * i], b = gIn.items[2u * i + 1u];
    Ray r = cameraRay(gScene.camera, a.xy);
    gOut.values[4u * i] = vec4(r.d, 0.0);
    float pmf = 0.0;
    uint light = gScene.lightCount > 0u ? sampleLightIndex(a.z, pmf) : 0xffffffffu;
    gOut.values[4u * i + 1u] = vec4(uintBitsToFloat(light), pmf, lightPmf(light), 0.0);
    vec4 s0 = vec4(0.0), s1 = vec4(0.0);
    if (light != 0xffffffffu && gSceneLights.lights[light].type != kLightEnvironment) {
        PackedLight l = gSceneLights.lights[light];
        LightSample s = sampleLight(l, b.xyz, vec2(a.w, b.w));
        s0 = vec4(s.p, s.pdf);
        s1 = vec4(s.L, lightPdf(l, b.xyz, s.p, s.n));
    }
    gOut.values[4u * i + 2u] = s0;
    gOut.values[4u * i + 3u] = s1;
}
