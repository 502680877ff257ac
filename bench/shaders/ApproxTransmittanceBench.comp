#version 460
// ApproxTransmittanceBench: one primary ray per pixel through volume 0, one Baseline transmittance per kernel
// variant (MODE): 0 T* (conservative level 1), 1 four distance samples (conservative level 1), 2 T~ (level 1,
// 1 voxel), 3 T~ (level 2, 1.5 voxels), 4 T (level 0, exact trilinear), 5 regular tracking of level 0 (nearest).
// Writes the result so that nothing is optimized away, and the walks cut short (none expected) in .y.
#include "camera.glsl"
#include "volume/ApproxTransmittance.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, std430) writeonly buffer Out { vec2 values[]; } gOut;
layout(push_constant) uniform Push { uvec2 size; } pc;

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (any(greaterThanEqual(p, pc.size))) return;
    Ray r = cameraPrimaryRay(gScene.camera, p, false);
    uint truncations = 0u, steps;
    bool truncated = false;
    float v = 0.0;
#if MODE == 0
    v = approxTStar(0u, r, 1u, kPyramidConservative, truncations);
#elif MODE == 1
    Rng rng = rngCreate(p, 0u, 0u, 0u, 1u);
    DistanceSamples d = approxSampleDistances(0u, r, 1u, kPyramidConservative, 4u, rng);
    v = dot(d.pdf, vec4(1.0));
    truncated = d.truncated;
#elif MODE == 2
    v = approxTTilde(0u, r, 1u, kPyramidDensity, 1.0, truncations);
#elif MODE == 3
    v = approxTTilde(0u, r, 2u, kPyramidDensity, 1.5, truncations);
#elif MODE == 4
    v = regularTransmittanceOf(regularSource(0u, 0u, kPyramidDensity, true), r, steps, truncated);
#else
    v = regularTransmittanceOf(regularSource(0u, 0u, kPyramidDensity, false), r, steps, truncated);
#endif
    gOut.values[p.y * pc.size.x + p.x] = vec2(v, float(truncations + (truncated ? 1u : 0u)));
}
