#version 460
// DisplayEncode: turns a graph output into what the window shows: linear radiance gets exposure and the sRGB
// transfer function; an output that is already display-referred passes through; one-channel outputs are grey.
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0) uniform sampler2D gInput;
layout(binding = 1, rgba8) uniform writeonly image2D gOutput;
layout(push_constant) uniform Push {
    uvec2 size;
    float exposure;       // stops
    uint displayReferred; // 1: copy as is
    uint channels;        // 1: replicate red
} pc;

#include "color.glsl"

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(uvec2(p), pc.size))) return;
    vec4 v = texelFetch(gInput, p, 0);
    if (pc.channels == 1u) v.rgb = v.rrr;
    vec3 c = pc.displayReferred != 0u ? clamp(v.rgb, 0.0, 1.0) : linearToSrgb(v.rgb * exp2(pc.exposure));
    // Non-finite values show as magenta, so a NaN never hides as black.
    if (any(isnan(v.rgb)) || any(isinf(v.rgb))) c = vec3(1.0, 0.0, 1.0);
    imageStore(gOutput, p, vec4(c, 1.0));
}
