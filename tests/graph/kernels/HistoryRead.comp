#version 460
// Test kernel: forwards last frame's value of a history edge input.
// out = (historyValid ? prev.x : 0, historyValid, prev.x as bound, 0): .z shows what the input holds when history is
// invalid (it must be zero).
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0, rgba32f) uniform readonly image2D gPrev;
layout(binding = 1, rgba32f) uniform writeonly image2D gOut;
layout(push_constant) uniform Push { uvec2 size; uint historyValid; } pc;
void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(uvec2(p), pc.size))) return;
    float prev = imageLoad(gPrev, p).x;
    float valid = pc.historyValid != 0u ? 1.0 : 0.0;
    imageStore(gOut, p, vec4(valid * prev, valid, prev, 0.0));
}
