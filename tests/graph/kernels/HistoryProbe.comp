#version 460
// Test kernel: count = historyValid ? previous count + 1 : 0, per pixel, through a history field.
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0, r32f) uniform readonly image2D gPrevious;
layout(binding = 1, r32f) uniform writeonly image2D gCurrent;
layout(binding = 2, r32f) uniform writeonly image2D gOutput;
layout(push_constant) uniform Push { uvec2 size; uint historyValid; } pc;
void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(uvec2(p), pc.size))) return;
    float count = pc.historyValid != 0u ? imageLoad(gPrevious, p).x + 1.0 : 0.0;
    imageStore(gCurrent, p, vec4(count));
    imageStore(gOutput, p, vec4(count));
}
