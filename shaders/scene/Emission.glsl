// Emission: what a ray sees of an emitter it hits, the same for the path sampler (shaders/path/NullScatteringPath.glsl)
// and the Baseline (shaders/restir/BaselineTarget.glsl): an area light's radiance toward the ray (quads and emissive
// triangles, lights.glsl), else a surface material's emission.
#ifndef GHOST_EMISSION_GLSL
#define GHOST_EMISSION_GLSL

#include "lights.glsl"
#include "scene/Surface.glsl"

// The radiance the area light `li` (a quad or an emissive triangle) sends back along a ray of direction `dir` that
// hits it, and the light's normal n.
vec3 areaLightRadianceAlong(uint li, vec3 dir, out vec3 n) {
    PackedLight l = gSceneLights.lights[li];
    n = normalize(cross(l.e1, l.e2));
    return areaLightRadiance(l, n, -dir);
}

// What the surface hit `sh` (material m) of a ray of direction `dir` sends back along it, Le: the radiance of its
// triangle's area light (returns the light's index; n the light's normal), else the material's emission (returns
// 0xffffffff: no light sample reaches it; n is zero).
uint surfaceEmission(SurfaceHit sh, Material m, vec3 dir, out vec3 Le, out vec3 n) {
    uint li = triangleLightIndex(sh.triangle);
    if (li != 0xffffffffu) Le = areaLightRadianceAlong(li, dir, n);
    else Le = m.emission, n = vec3(0.0);
    return li;
}

#endif
