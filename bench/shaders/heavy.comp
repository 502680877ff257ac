#version 460
// Benchmark kernel: a small single-scattering volume renderer over procedural noise, with enough inlined
// functions and loops to make pipeline creation cost visible (as the real passes will).
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0, rgba32f) uniform writeonly image2D gOutput;
layout(push_constant) uniform Push { uvec2 size; uint frame; float densityScale; } pc;

uint hash(uint x) { x ^= x >> 16; x *= 0x7feb352du; x ^= x >> 15; x *= 0x846ca68bu; x ^= x >> 16; return x; }
float rnd(inout uint s) { s = hash(s); return float(s >> 8) * (1.0 / 16777216.0); }
float noise3(vec3 p) {
    vec3 i = floor(p), f = fract(p);
    f = f * f * (3.0 - 2.0 * f);
    float n = 0.0;
    for (int z = 0; z < 2; ++z)
        for (int y = 0; y < 2; ++y)
            for (int x = 0; x < 2; ++x) {
                vec3 c = i + vec3(x, y, z);
                float h = float(hash(uint(c.x) * 73856093u ^ uint(c.y) * 19349663u ^ uint(c.z) * 83492791u) & 0xffffu) / 65535.0;
                vec3 w = mix(1.0 - f, f, vec3(x, y, z));
                n += h * w.x * w.y * w.z;
            }
    return n;
}
float density(vec3 p) {
    float d = 0.0, a = 0.5;
    for (int o = 0; o < 5; ++o) { d += a * noise3(p * float(1 << o)); a *= 0.5; }
    return max(d - 0.35, 0.0) * pc.densityScale * smoothstep(1.2, 0.8, length(p));
}
float transmittance(vec3 o, vec3 d, float tMax, inout uint s) {
    float T = 1.0, t = 0.0, maj = pc.densityScale;
    for (int i = 0; i < 256; ++i) {
        t -= log(1.0 - rnd(s)) / maj;
        if (t >= tMax) break;
        T *= 1.0 - density(o + t * d) / maj;
        if (T < 0.05) { if (rnd(s) > 0.5) return 0.0; T *= 2.0; }
    }
    return T;
}
vec3 radiance(vec3 o, vec3 d, inout uint s) {
    vec3 L = vec3(0.0), beta = vec3(1.0);
    float maj = pc.densityScale;
    vec3 sunDir = normalize(vec3(0.4, 0.8, 0.3));
    for (int bounce = 0; bounce < 4; ++bounce) {
        float t = 0.0;
        bool scattered = false;
        for (int i = 0; i < 256; ++i) {
            t -= log(1.0 - rnd(s)) / maj;
            if (t > 4.0) break;
            vec3 x = o + t * d;
            if (rnd(s) < density(x) / maj) { o = x; scattered = true; break; }
        }
        if (!scattered) { L += beta * mix(vec3(0.6, 0.7, 0.9), vec3(1.0), d.y * 0.5 + 0.5); break; }
        beta *= 0.9;
        L += beta * vec3(3.0) * transmittance(o, sunDir, 4.0, s) / (4.0 * 3.14159265);
        float z = 1.0 - 2.0 * rnd(s), phi = 6.2831853 * rnd(s), r = sqrt(max(0.0, 1.0 - z * z));
        d = vec3(r * cos(phi), r * sin(phi), z);
    }
    return L;
}
void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (any(greaterThanEqual(p, pc.size))) return;
    uint s = hash(p.x + p.y * pc.size.x + pc.frame * 7919u);
    vec2 uv = (vec2(p) + 0.5) / vec2(pc.size) * 2.0 - 1.0;
    vec3 o = vec3(0.0, 0.0, 3.0), d = normalize(vec3(uv.x, -uv.y, -1.5));
    imageStore(gOutput, ivec2(p), vec4(radiance(o, d, s), 1.0));
}
