// envmap: the environment's radiance, importance sampling and pdf, matching framework/scene/EnvMap.cpp.
// Convention (DESIGN.md): direction d maps to u = 0.5 + atan2(d.x, -d.z) / (2 pi), v = acos(d.y) / pi, row 0 up;
// the map is turned by rotateRadians about +Y. The radiance is piecewise constant per texel (texelFetch), which is
// exactly the function the distribution samples: pdf(d) = f(texel) / integral / (2 pi^2 sin(theta)).
// A constant environment is sampled uniformly over the sphere.
#ifndef GHOST_ENVMAP_GLSL
#define GHOST_ENVMAP_GLSL

#include "math.glsl"
#include "scene/SceneBindings.glsl"

vec2 envDirectionToUv(vec3 d) {
    float u = 0.5 + atan(d.x, -d.z) * kInv2Pi;
    // acos(d.y) for a unit d, through atan: GLSL's acos may be far less precise (llvmpipe: ~1e-4), which moves
    // directions near a row boundary into the neighbouring row.
    float v = atan(length(d.xz), d.y) * kInvPi;
    return vec2(u - floor(u), v);
}

vec3 envUvToDirection(vec2 uv) {
    float phi = 2.0 * kPi * (uv.x - 0.5), theta = kPi * uv.y;
    float sinTheta = sin(theta);
    return vec3(sinTheta * sin(phi), cos(theta), -sinTheta * cos(phi));
}

// World <-> map frame (rotation about +Y).
vec3 envToMap(vec3 d) {
    float c = cos(gScene.env.rotateRadians), s = sin(gScene.env.rotateRadians);
    return vec3(c * d.x - s * d.z, d.y, s * d.x + c * d.z);
}
vec3 envToWorld(vec3 d) {
    float c = cos(gScene.env.rotateRadians), s = sin(gScene.env.rotateRadians);
    return vec3(c * d.x + s * d.z, d.y, -s * d.x + c * d.z);
}

ivec2 envTexelOf(vec2 uv) {
    ivec2 size = ivec2(gScene.env.width, gScene.env.height);
    return min(ivec2(uv * vec2(size)), size - 1);
}

// Radiance arriving from world direction d.
vec3 envEval(vec3 d) {
    if (gScene.env.isConstant != 0u) return gScene.env.constantRadiance;
    return texelFetch(gSceneEnvMap, envTexelOf(envDirectionToUv(envToMap(d))), 0).rgb;
}

// The sampling function f = luminance * sin(theta of the texel row) at a texel (just sin(theta) for an all-black
// map, which the host samples by solid angle instead).
float envTexelFunction(ivec2 t) {
    float sinRow = sin(kPi * (float(t.y) + 0.5) / float(gScene.env.height));
    if (!(luminance(gScene.envAverage) > 0.0)) return sinRow;
    return luminance(texelFetch(gSceneEnvMap, t, 0).rgb) * sinRow;
}

// Index i with cdf[i] <= u < cdf[i + 1] among n intervals of gSceneEnvCdf starting at `base` (empty intervals are
// skipped, as std::upper_bound does on the CPU); `offset` is the position of u within it.
uint envFindInterval(uint base, uint n, float u, out float offset) {
    uint lo = 1u, hi = n + 1u;  // first j in [1, n] with cdf[j] > u, or n + 1
    while (lo < hi) {
        uint mid = (lo + hi) >> 1u;
        if (gSceneEnvCdf.cdf[base + mid] > u) hi = mid;
        else lo = mid + 1u;
    }
    uint i = min(lo - 1u, n - 1u);
    float c0 = gSceneEnvCdf.cdf[base + i], width = gSceneEnvCdf.cdf[base + i + 1u] - c0;
    offset = width > 0.0 ? clamp((u - c0) / width, 0.0, 1.0) : 0.5;
    return i;
}

// Solid-angle pdf of envSample returning world direction d.
float envPdf(vec3 d) {
    if (gScene.env.isConstant != 0u) return 1.0 / (4.0 * kPi);
    vec3 m = envToMap(d);
    float sinTheta = sqrt(max(0.0, 1.0 - m.y * m.y));
    if (!(sinTheta > 0.0)) return 0.0;
    float f = envTexelFunction(envTexelOf(envDirectionToUv(m)));
    return f / gScene.env.integral / (2.0 * kPi * kPi * sinTheta);
}

// Importance-samples a world direction from two uniforms; returns it with its radiance and solid-angle pdf.
vec3 envSample(vec2 u, out vec3 radiance, out float pdf) {
    if (gScene.env.isConstant != 0u) {
        float z = 1.0 - 2.0 * u.x, r = sqrt(max(0.0, 1.0 - z * z)), phi = 2.0 * kPi * u.y;
        radiance = gScene.env.constantRadiance;
        pdf = 1.0 / (4.0 * kPi);
        return vec3(r * cos(phi), z, r * sin(phi));
    }
    uint W = gScene.env.width, H = gScene.env.height;
    float dv, du;
    uint y = envFindInterval(H * (W + 1u), H, u.y, dv);
    uint x = envFindInterval(y * (W + 1u), W, u.x, du);
    vec2 uv = vec2((float(x) + du) / float(W), (float(y) + dv) / float(H));
    vec3 d = envToWorld(envUvToDirection(uv));
    radiance = texelFetch(gSceneEnvMap, ivec2(x, y), 0).rgb;
    float sinTheta = sin(kPi * uv.y);
    float pdfUv = envTexelFunction(ivec2(x, y)) / gScene.env.integral;
    pdf = sinTheta > 0.0 ? pdfUv / (2.0 * kPi * kPi * sinTheta) : 0.0;
    return d;
}

#endif
