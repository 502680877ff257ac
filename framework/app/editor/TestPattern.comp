#version 460
// TestPattern: the editor's stand-in renderer until the render graph lands. Three spheres bob over a ground plane
// under a sky, seen through the editor's camera, with an animated pattern on the ground, so camera input,
// animation and graph switching are all visible. PALETTE (a host #define) picks the look: 0 warm with a
// checkerboard, 1 cool with concentric rings. Output is display-referred (sRGB-encoded) RGBA8.
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0, rgba8) uniform writeonly image2D gOutput;
layout(push_constant) uniform Push {
    vec4 camPos;      // xyz: position
    vec4 camForward;  // xyz: unit view direction; w: tan(fovY / 2)
    vec4 camRight;    // xyz: unit right
    vec4 camUp;       // xyz: unit up (orthogonal to forward)
    uvec2 size;
    float time;
    uint frame;
} pc;

#ifndef PALETTE
#define PALETTE 0
#endif

// Nearest hit of a ray with a sphere (t > 0), or -1.
float hitSphere(vec3 o, vec3 d, vec3 c, float r) {
    vec3 oc = o - c;
    float b = dot(oc, d);
    float disc = b * b - dot(oc, oc) + r * r;
    if (disc < 0.0) return -1.0;
    float t = -b - sqrt(disc);
    return t > 1e-4 ? t : -1.0;
}

vec3 sky(vec3 d) {
#if PALETTE == 0
    return mix(vec3(0.95, 0.85, 0.7), vec3(0.35, 0.5, 0.85), clamp(d.y * 1.5 + 0.2, 0.0, 1.0));
#else
    return mix(vec3(0.05, 0.1, 0.12), vec3(0.02, 0.3, 0.35), clamp(d.y * 1.5 + 0.2, 0.0, 1.0));
#endif
}

vec3 groundAlbedo(vec2 p) {
#if PALETTE == 0
    float checker = mod(floor(p.x + pc.time * 0.5) + floor(p.y), 2.0);
    return mix(vec3(0.8, 0.75, 0.7), vec3(0.35, 0.25, 0.2), checker);
#else
    float rings = 0.5 + 0.5 * sin(length(p) * 6.0 - pc.time * 3.0);
    return mix(vec3(0.05, 0.2, 0.25), vec3(0.3, 0.9, 0.8), rings);
#endif
}

vec3 sphereAlbedo(int i) {
#if PALETTE == 0
    return i == 0 ? vec3(0.9, 0.3, 0.15) : i == 1 ? vec3(0.95, 0.7, 0.2) : vec3(0.8, 0.45, 0.6);
#else
    return i == 0 ? vec3(0.2, 0.5, 0.95) : i == 1 ? vec3(0.3, 0.95, 0.6) : vec3(0.7, 0.7, 0.95);
#endif
}

vec3 sphereCenter(int i) {
    float phase = float(i) * 2.094;
    return vec3(float(i - 1) * 1.2, 0.5 + 0.25 * sin(pc.time * 2.0 + phase), 0.0);
}

float linearToSrgb(float x) {
    x = clamp(x, 0.0, 1.0);
    return x <= 0.0031308 ? 12.92 * x : 1.055 * pow(x, 1.0 / 2.4) - 0.055;
}

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (any(greaterThanEqual(p, pc.size))) return;
    // Primary ray: pixel (0,0) is the top-left.
    vec2 ndc = (vec2(p) + 0.5) / vec2(pc.size) * 2.0 - 1.0;
    float aspect = float(pc.size.x) / float(pc.size.y);
    float tanHalf = pc.camForward.w;
    vec3 d = normalize(pc.camForward.xyz + ndc.x * aspect * tanHalf * pc.camRight.xyz -
                       ndc.y * tanHalf * pc.camUp.xyz);
    vec3 o = pc.camPos.xyz;

    // Closest of the spheres and the ground plane y = 0.
    float tBest = 1e30;
    int hit = -1;  // -1 none, 0..2 spheres, 3 ground
    for (int i = 0; i < 3; ++i) {
        float t = hitSphere(o, d, sphereCenter(i), 0.4);
        if (t > 0.0 && t < tBest) { tBest = t; hit = i; }
    }
    if (d.y < -1e-4) {
        float t = -o.y / d.y;
        if (t > 0.0 && t < tBest) { tBest = t; hit = 3; }
    }

    // Shade: one directional light with a hard shadow from the spheres, plus ambient.
    vec3 color = sky(d);
    if (hit >= 0) {
        vec3 x = o + tBest * d;
        vec3 n = hit == 3 ? vec3(0.0, 1.0, 0.0) : normalize(x - sphereCenter(hit));
        vec3 albedo = hit == 3 ? groundAlbedo(x.xz) : sphereAlbedo(hit);
        vec3 l = normalize(vec3(0.5, 0.9, 0.3));
        float visible = 1.0;
        for (int i = 0; i < 3; ++i)
            if (i != hit && hitSphere(x + n * 1e-3, l, sphereCenter(i), 0.4) > 0.0) visible = 0.0;
        color = albedo * (0.15 + 0.85 * visible * max(dot(n, l), 0.0));
        if (hit == 3) color = mix(color, sky(d), clamp(tBest / 40.0, 0.0, 1.0));  // haze toward the horizon
    }
    imageStore(gOutput, ivec2(p), vec4(linearToSrgb(color.r), linearToSrgb(color.g), linearToSrgb(color.b), 1.0));
}
