#version 460
// EnvSample: per uniform pair, envSample's direction, pdf and radiance, and envPdf of that direction; per given
// direction, envEval and envPdf.
#include "envmap.glsl"

layout(local_size_x = 64) in;
layout(set = 0, binding = 0, std430) readonly buffer Us { vec2 us[]; } gUs;
layout(set = 0, binding = 1, std430) readonly buffer Dirs { vec4 dirs[]; } gDirs;
layout(set = 0, binding = 2, std430) writeonly buffer Out { vec4 values[]; } gOut;  // 4 per item
layout(push_constant) uniform Push { uint count; } pc;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= pc.count) return;
    vec3 L;
    float pdf;
    vec3 d = envSample(gUs.us[i], L, pdf);
    gOut.values[4u * i] = vec4(d, pdf);
    gOut.values[4u * i + 1u] = vec4(L, envPdf(d));
    vec3 q = gDirs.dirs[i].xyz;
    gOut.values[4u * i + 2u] = vec4(envEval(q), envPdf(q));
    gOut.values[4u * i + 3u] = vec4(0.0);
}
