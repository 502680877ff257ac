// phase: the Henyey-Greenstein phase function: evaluation, sampling and pdf (pbrt-v4 section 11.3.1). Directions
// follow the light transport of a path: `dIn` is the direction the path travels into the scattering point (the
// ray's direction), `wi` the direction it leaves along; cosTheta = dot(dIn, wi), so g > 0 scatters forward.
// The function is normalized over the sphere and sampled exactly, so sampling weight p / pdf is 1.
#ifndef GHOST_PHASE_GLSL
#define GHOST_PHASE_GLSL

#include "math.glsl"

// p(cosTheta) = (1 - g^2) / (4 pi (1 + g^2 - 2 g cosTheta)^(3/2)).
float hgPhase(float cosTheta, float g) {
    float denom = 1.0 + g * g - 2.0 * g * cosTheta;
    return (1.0 - g * g) / (4.0 * kPi * denom * sqrt(max(denom, 1e-12)));
}

float hgEval(vec3 dIn, vec3 wi, float g) { return hgPhase(dot(dIn, wi), g); }
float hgPdf(vec3 dIn, vec3 wi, float g) { return hgPhase(dot(dIn, wi), g); }

// An orthonormal frame around unit n (Duff et al. 2017).
void orthonormalBasis(vec3 n, out vec3 t, out vec3 b) {
    float s = n.z >= 0.0 ? 1.0 : -1.0;
    float a = -1.0 / (s + n.z);
    float c = n.x * n.y * a;
    t = vec3(1.0 + s * n.x * n.x * a, s * c, -s * n.x);
    b = vec3(c, s + n.y * n.y * a, -n.y);
}

// Samples wi around dIn from two uniforms (inverse CDF of cosTheta); returns the solid-angle pdf (= the value).
vec3 hgSample(vec3 dIn, float g, vec2 u, out float pdf) {
    float cosTheta;
    if (abs(g) < 1e-3) {
        cosTheta = 1.0 - 2.0 * u.x;
    } else {
        float sq = (1.0 - g * g) / (1.0 - g + 2.0 * g * u.x);
        cosTheta = clamp((1.0 + g * g - sq * sq) / (2.0 * g), -1.0, 1.0);
    }
    float sinTheta = sqrt(max(0.0, 1.0 - cosTheta * cosTheta)), phi = 2.0 * kPi * u.y;
    vec3 t, b;
    orthonormalBasis(dIn, t, b);
    pdf = hgPhase(cosTheta, g);
    return normalize(sinTheta * cos(phi) * t + sinTheta * sin(phi) * b + cosTheta * dIn);
}

#endif
