// bsdf: the surface model of glTF's metallic/roughness materials as the path tracer uses it: a linear blend of a
// Lambertian lobe (weight 1 - metallic, albedo baseColor) and a GGX microfacet conductor (weight metallic,
// Schlick Fresnel with F0 = baseColor, Smith height-correlated masking-shadowing, alpha = roughness^2).
// Decision: no dielectric specular coat on the diffuse lobe, so a white metallic-0 surface has albedo exactly 1
// (the white-furnace test relies on it). Reflection only; directions point away from the surface; `n` is the
// shading normal on the side of wo. Sampling picks the GGX lobe with probability `metallic`, the cosine-weighted
// diffuse lobe otherwise; pdfs are of the mixture, in solid angle.
#ifndef GHOST_BSDF_GLSL
#define GHOST_BSDF_GLSL

#include "math.glsl"
#include "phase.glsl"  // orthonormalBasis
#include "scene/SceneTypes.glsl"

const float kMinGgxAlpha = 1e-3;  // near-mirror surfaces stay a (sharp) GGX lobe: no delta case anywhere

float ggxAlpha(Material m) { return max(m.roughness * m.roughness, kMinGgxAlpha); }

// GGX normal distribution D(h) with cosThetaH = dot(n, h).
float ggxD(float cosThetaH, float alpha) {
    float a2 = alpha * alpha, c2 = cosThetaH * cosThetaH;
    float d = c2 * (a2 - 1.0) + 1.0;
    return a2 / (kPi * d * d);
}

// Smith Lambda for GGX at cosTheta.
float ggxLambda(float cosTheta, float alpha) {
    float c2 = max(cosTheta * cosTheta, 1e-12);
    float tan2 = max(0.0, 1.0 - c2) / c2;
    return 0.5 * (-1.0 + sqrt(1.0 + alpha * alpha * tan2));
}

// Height-correlated masking-shadowing G2.
float ggxG2(float cosO, float cosI, float alpha) { return 1.0 / (1.0 + ggxLambda(cosO, alpha) + ggxLambda(cosI, alpha)); }

vec3 schlickFresnel(vec3 F0, float cosTheta) {
    float m = clamp(1.0 - cosTheta, 0.0, 1.0);
    float m2 = m * m;
    return F0 + (1.0 - F0) * (m2 * m2 * m);
}

// f(wo, wi) (without the cosine).
vec3 bsdfEval(Material m, vec3 n, vec3 wo, vec3 wi) {
    float cosO = dot(n, wo), cosI = dot(n, wi);
    if (cosO <= 0.0 || cosI <= 0.0) return vec3(0.0);
    vec3 f = (1.0 - m.metallic) * m.baseColor * kInvPi;
    if (m.metallic > 0.0) {
        vec3 h = normalize(wo + wi);
        float alpha = ggxAlpha(m);
        vec3 F = schlickFresnel(m.baseColor, dot(wo, h));
        f += m.metallic * F * (ggxD(dot(n, h), alpha) * ggxG2(cosO, cosI, alpha) / (4.0 * cosO * cosI));
    }
    return f;
}

// Solid-angle pdf of bsdfSample returning wi.
float bsdfPdf(Material m, vec3 n, vec3 wo, vec3 wi) {
    float cosO = dot(n, wo), cosI = dot(n, wi);
    if (cosO <= 0.0 || cosI <= 0.0) return 0.0;
    float pdf = (1.0 - m.metallic) * cosI * kInvPi;
    if (m.metallic > 0.0) {
        vec3 h = normalize(wo + wi);
        // D(h) cosThetaH / (4 |wo.h|): the half-vector density mapped to wi.
        pdf += m.metallic * ggxD(dot(n, h), ggxAlpha(m)) * dot(n, h) / (4.0 * max(dot(wo, h), 1e-12));
    }
    return pdf;
}

// Samples wi from three uniforms (u.x picks the lobe); returns false below the surface. pdf as bsdfPdf.
bool bsdfSample(Material m, vec3 n, vec3 wo, vec3 u, out vec3 wi, out float pdf) {
    vec3 t, b;
    orthonormalBasis(n, t, b);
    if (u.x < m.metallic) {
        // GGX half vector from D(h) cosThetaH.
        float alpha = ggxAlpha(m);
        float tan2 = alpha * alpha * u.y / max(1.0 - u.y, 1e-12);
        float cosH = 1.0 / sqrt(1.0 + tan2), sinH = sqrt(max(0.0, 1.0 - cosH * cosH)), phi = 2.0 * kPi * u.z;
        vec3 h = sinH * cos(phi) * t + sinH * sin(phi) * b + cosH * n;
        wi = reflect(-wo, h);
    } else {
        // Cosine-weighted hemisphere (Malley).
        float r = sqrt(u.y), phi = 2.0 * kPi * u.z;
        wi = r * cos(phi) * t + r * sin(phi) * b + sqrt(max(0.0, 1.0 - u.y)) * n;
    }
    wi = normalize(wi);
    pdf = bsdfPdf(m, n, wo, wi);
    return pdf > 0.0;
}

#endif
