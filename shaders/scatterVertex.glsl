// scatterVertex: a real scattering vertex of a path, in the medium (Henyey-Greenstein phase function) or on a
// surface (bsdf.glsl), behind one interface so that next-event estimation, MIS and direction sampling are
// written once: scatterEval gives f_p (medium) or f * |cos| (surface) for an outgoing direction, scatterPdf its
// solid-angle sampling density, scatterSample draws the next direction.
#ifndef GHOST_SCATTER_VERTEX_GLSL
#define GHOST_SCATTER_VERTEX_GLSL

#include "bsdf.glsl"
#include "phase.glsl"
#include "ray.glsl"

struct ScatterVertex {
    vec3 x;
    bool surface;
    vec3 dIn;        // direction the path arrived along (unit)
    float g;         // medium: Henyey-Greenstein anisotropy
    vec3 n;          // surface: shading normal on the side of -dIn
    vec3 ng;         // surface: geometric normal on the side of -dIn
    Material material;
};

ScatterVertex mediumVertex(vec3 x, vec3 dIn, float g) {
    ScatterVertex v;
    v.x = x, v.surface = false, v.dIn = dIn, v.g = g, v.n = vec3(0.0), v.ng = vec3(0.0);
    v.material = Material(vec3(0.0), 0.0, vec3(0.0), 1.0);
    return v;
}

ScatterVertex surfaceVertex(vec3 x, vec3 dIn, vec3 n, vec3 ng, Material m) {
    ScatterVertex v;
    v.x = x, v.surface = true, v.dIn = dIn, v.g = 0.0, v.n = n, v.ng = ng, v.material = m;
    return v;
}

// f_p(dIn, wi), or f(-dIn, wi) |cos(n, wi)| on a surface (zero below the geometric surface: no light leaks).
vec3 scatterEval(ScatterVertex v, vec3 wi) {
    if (!v.surface) return vec3(hgEval(v.dIn, wi, v.g));
    if (dot(v.ng, wi) <= 0.0) return vec3(0.0);
    return bsdfEval(v.material, v.n, -v.dIn, wi) * abs(dot(v.n, wi));
}

float scatterPdf(ScatterVertex v, vec3 wi) {
    if (!v.surface) return hgPdf(v.dIn, wi, v.g);
    if (dot(v.ng, wi) <= 0.0) return 0.0;
    return bsdfPdf(v.material, v.n, -v.dIn, wi);
}

// Draws wi from three uniforms; `weight` = scatterEval / pdf. False when the sample is invalid (absorbed).
bool scatterSample(ScatterVertex v, vec3 u, out vec3 wi, out float pdf, out vec3 weight) {
    weight = vec3(0.0);
    if (!v.surface) {
        wi = hgSample(v.dIn, v.g, u.yz, pdf);
        weight = vec3(1.0);
        return pdf > 0.0;
    }
    if (!bsdfSample(v.material, v.n, -v.dIn, u, wi, pdf)) return false;
    vec3 f = scatterEval(v, wi);
    if (!(pdf > 0.0) || f == vec3(0.0)) return false;
    weight = f / pdf;
    return true;
}

// Origin of a ray leaving the vertex along w (surfaces: offset to the side w leaves on).
vec3 scatterRayOrigin(ScatterVertex v, vec3 w) {
    if (!v.surface) return v.x;
    return offsetRayOrigin(v.x, dot(v.ng, w) > 0.0 ? v.ng : -v.ng);
}

#endif
