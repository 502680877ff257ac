#version 460
// ToneMapper kernel: exposure, then the tone curve (0 linear clamp, 1 Reinhard, 2 ACES fit by Narkowicz 2015),
// then the sRGB transfer function; alpha is 1.
#include "color.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0) uniform sampler2D gInput;
layout(binding = 1, rgba8) uniform writeonly image2D gOutput;
layout(push_constant) uniform Push { uvec2 size; float scale; uint op; uint srgb; } pc;

vec3 toneCurve(vec3 x, uint op) {
    if (op == 1u) return x / (1.0 + x);
    if (op == 2u) return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
    return clamp(x, 0.0, 1.0);
}

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(uvec2(p), pc.size))) return;
    vec3 x = max(texelFetch(gInput, p, 0).rgb * pc.scale, vec3(0.0));
    vec3 c = toneCurve(x, pc.op);
    if (pc.srgb != 0u) c = linearToSrgb(c);
    imageStore(gOutput, p, vec4(c, 1.0));
}
