#version 460
// Test source: every pixel = base + step * frame (per channel: x, 2x, 3x, 1), NaN on frame nanFrame.
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0, rgba32f) uniform writeonly image2D gOutput;
layout(push_constant) uniform Push { uvec2 size; float base; float step; uint frame; uint nanFrame; } pc;
void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(uvec2(p), pc.size))) return;
    float v = pc.base + pc.step * float(pc.frame);
    if (pc.frame == pc.nanFrame) v = uintBitsToFloat(0x7fc00000u);
    imageStore(gOutput, p, vec4(v, 2.0 * v, 3.0 * v, 1.0));
}
