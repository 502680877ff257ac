#version 460
// Self-check kernel: shades an analytic sphere under a sky gradient. The host evaluates the same closed form
// on the CPU and compares, so a wrong compiler, driver or binding shows up as a failed check.
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0, rgba32f) uniform writeonly image2D gOutput;
layout(push_constant) uniform Push { uvec2 size; } pc;

vec3 shade(vec2 uv) {
    vec3 dir = normalize(vec3(uv.x, -uv.y, -1.5));
    vec3 sky = mix(vec3(0.9, 0.95, 1.0), vec3(0.25, 0.45, 0.85), clamp(dir.y * 0.5 + 0.5, 0.0, 1.0));
    // Unit sphere at (0, 0, -4): solve |t*dir - c|^2 = 1.
    vec3 c = vec3(0.0, 0.0, -4.0);
    float b = dot(dir, c);
    float disc = b * b - dot(c, c) + 1.0;
    if (disc < 0.0) return sky;
    float t = b - sqrt(disc);
    vec3 n = normalize(t * dir - c);
    float diffuse = max(dot(n, normalize(vec3(0.6, 0.8, 0.4))), 0.0);
    return vec3(0.9, 0.35, 0.2) * (0.1 + 0.9 * diffuse);
}

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (any(greaterThanEqual(p, pc.size))) return;
    vec2 uv = (vec2(p) + 0.5) / vec2(pc.size) * 2.0 - 1.0;
    uv.x *= float(pc.size.x) / float(pc.size.y);
    imageStore(gOutput, ivec2(p), vec4(shade(uv), 1.0));
}
