#version 460
// PyramidLookup: per world position, volume pc.volume's nearest and trilinear values (grid units) at level pc.level
// of copy pc.copy, read through shaders/volume/DensityPyramid.glsl, and pyramidSigmaT's trilinear extinction.
#include "volume/DensityPyramid.glsl"

layout(local_size_x = 64) in;
layout(set = 0, binding = 0, std430) readonly buffer Points { vec4 points[]; } gPoints;
layout(set = 0, binding = 1, std430) writeonly buffer Out { vec4 values[]; } gOut;  // nearest, trilinear, sigma_t, 0
layout(push_constant) uniform Push { uint count; uint volume; uint level; uint copy; } pc;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= pc.count) return;
    vec3 x = gPoints.points[i].xyz;
    PyramidGrid g = pyramidGrid(pc.volume, pc.level, pc.copy);
    vec3 u = pyramidWorldToLevel(g, x);
    float nearest = pyramidNearest(g, u);
    float trilinear = pyramidTrilinear(g, u);
    gOut.values[i] = vec4(nearest, trilinear, pyramidSigmaT(pc.volume, x, pc.level, pc.copy, true), 0.0);
}
