#version 460
// TestPattern kernel: ramps in red and green, a checkerboard in blue, and a white disc moving right each frame.
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0, rgba32f) uniform writeonly image2D gOutput;
layout(push_constant) uniform Push {
    uvec2 size;
    uint frame;
    uint checkerSize;
    float speed;
    float brightness;
} pc;

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (any(greaterThanEqual(p, pc.size))) return;
    vec2 uv = (vec2(p) + 0.5) / vec2(pc.size);
    float checker = float(((p.x / pc.checkerSize) + (p.y / pc.checkerSize)) & 1u);
    vec3 c = vec3(uv.x, uv.y, 0.25 + 0.5 * checker);
    // Disc centre moves right `speed` pixels per frame, wrapping around.
    float radius = 0.15 * float(min(pc.size.x, pc.size.y));
    vec2 centre = vec2(mod(float(pc.frame) * pc.speed, float(pc.size.x)), 0.5 * float(pc.size.y));
    if (distance(vec2(p) + 0.5, centre) < radius) c = vec3(1.0);
    imageStore(gOutput, ivec2(p), vec4(c * pc.brightness, 1.0));
}
