#version 460
// Test kernel: an exponential moving average, ema = (1 - alpha) * previous + alpha * x, per pixel.
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0, rgba32f) uniform readonly image2D gPrevious;
layout(binding = 1, rgba32f) uniform writeonly image2D gEma;
layout(push_constant) uniform Push { uvec2 size; float alpha; float x; } pc;
void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(uvec2(p), pc.size))) return;
    float previous = imageLoad(gPrevious, p).x;
    imageStore(gEma, p, vec4((1.0 - pc.alpha) * previous + pc.alpha * pc.x, 0.0, 0.0, 0.0));
}
