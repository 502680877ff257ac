// lights: choosing a light in proportion to power (the scene's CDF), sampling a point on it, and the pdfs MIS
// needs; mirrors framework/scene/Lights.cpp. Quads, triangles and the environment give radiance, point and spot
// lights intensity. The environment entry (gScene.environmentLight) is sampled through envmap.glsl.
#ifndef GHOST_LIGHTS_GLSL
#define GHOST_LIGHTS_GLSL

#include "math.glsl"
#include "scene/SceneBindings.glsl"

struct LightSample {
    vec3 p;          // point on the light
    float distance;  // from the reference point to p
    vec3 n;          // light normal at p (zero for point and spot lights)
    float pdf;       // solid-angle density of wi given the light (1 for delta lights)
    vec3 wi;         // unit direction from the reference point to p
    bool delta;
    vec3 L;          // radiance arriving along -wi (point/spot: intensity / distance^2)
};

float lightPmf(uint index) {
    if (index >= gScene.lightCount) return 0.0;
    return gSceneLightCdf.cdf[index + 1u] - gSceneLightCdf.cdf[index];
}

// Picks a light in proportion to power: the first entry with cdf[i + 1] > u. Needs lightCount > 0.
uint sampleLightIndex(float u, out float pmf) {
    uint n = gScene.lightCount;
    uint lo = 1u, hi = n + 1u;
    while (lo < hi) {
        uint mid = (lo + hi) >> 1u;
        if (gSceneLightCdf.cdf[mid] > u) hi = mid;
        else lo = mid + 1u;
    }
    uint i = min(lo - 1u, n - 1u);
    pmf = lightPmf(i);
    return i;
}

bool lightIsArea(PackedLight l) { return l.type == kLightQuad || l.type == kLightTriangle; }

// Radiance leaving an area light at a point with normal n toward direction w (zero behind a one-sided light).
vec3 areaLightRadiance(PackedLight l, vec3 n, vec3 w) {
    if ((l.flags & kLightTwoSided) == 0u && dot(n, w) <= 0.0) return vec3(0.0);
    return l.emission;
}

// Samples a point on an area, point or spot light as seen from ref (area lights uniformly by area).
LightSample sampleLight(PackedLight l, vec3 ref, vec2 u) {
    LightSample s;
    s.p = vec3(0.0), s.n = vec3(0.0), s.wi = vec3(0.0), s.L = vec3(0.0);
    s.distance = 0.0, s.pdf = 0.0, s.delta = false;
    if (lightIsArea(l)) {
        float b1 = u.x, b2 = u.y;
        if (l.type == kLightTriangle) {
            float su = sqrt(u.x);
            b1 = 1.0 - su, b2 = u.y * su;
        }
        s.p = l.position + l.e1 * b1 + l.e2 * b2;
        s.n = normalize(cross(l.e1, l.e2));
        vec3 d = s.p - ref;
        s.distance = length(d);
        if (!(s.distance > 0.0)) return s;
        s.wi = d / s.distance;
        float cosL = abs(dot(s.n, s.wi));
        s.L = areaLightRadiance(l, s.n, -s.wi);
        s.pdf = cosL > 0.0 ? s.distance * s.distance / (l.area * cosL) : 0.0;
        return s;
    }
    s.delta = true;
    s.p = l.position;
    vec3 d = s.p - ref;
    s.distance = length(d);
    if (!(s.distance > 0.0)) return s;
    s.wi = d / s.distance;
    s.pdf = 1.0;
    float scale = 1.0 / (s.distance * s.distance);
    if (l.type == kLightSpot) {
        float a = l.cosFalloffEnd, b = l.cosFalloffStart, x = dot(l.e1, -s.wi);
        scale *= a == b ? (x < a ? 0.0 : 1.0) : smoothstep(a, b, x);
    }
    s.L = l.emission * scale;
    return s;
}

// Solid-angle pdf of sampleLight returning point p (normal n) from ref; 0 for delta lights.
float lightPdf(PackedLight l, vec3 ref, vec3 p, vec3 n) {
    if (!lightIsArea(l)) return 0.0;
    vec3 d = p - ref;
    float dist2 = dot(d, d);
    if (!(dist2 > 0.0)) return 0.0;
    float cosL = abs(dot(n, d)) / sqrt(dist2);
    return cosL > 0.0 ? dist2 / (l.area * cosL) : 0.0;
}

// Light index of an emissive mesh triangle, or 0xffffffff (for MIS when a BSDF-sampled ray hits it).
uint triangleLightIndex(uint triangle) { return gSceneTriangleLights.lights[triangle]; }

#endif
