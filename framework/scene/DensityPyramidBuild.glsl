// DensityPyramidBuild: what the two pyramid build kernels share (framework/scene/DensityPyramid.h): the level rule
// along one axis (DensityPyramidLayout.h) and the buffers they write. Every sum runs in a fixed order with
// `precise` (no fused multiply-add) so that a CPU twin in the same order gets the same bits.
#ifndef GHOST_DENSITY_PYRAMID_BUILD_GLSL
#define GHOST_DENSITY_PYRAMID_BUILD_GLSL

layout(set = 0, binding = 0, std430) buffer PyramidDensityBuffer { float values[]; } gPyramidDensity;
layout(set = 0, binding = 1, std430) buffer PyramidConservativeBuffer { float values[]; } gPyramidConservative;

// The voxels of the finer level that voxel i of a level averages along one axis, and their weights.
struct PyramidTaps {
    int first, count;
    vec3 w;
};

// n0: the finer level's size, n: this level's size (n0 == n: a copy), oddScale = 1 / (2n + 1).
PyramidTaps pyramidTaps(int n0, int n, int i, float oddScale) {
    PyramidTaps t;
    if (n0 == n) {
        t.first = i, t.count = 1, t.w = vec3(1.0, 0.0, 0.0);
    } else if ((n0 & 1) == 0) {
        t.first = 2 * i, t.count = 2, t.w = vec3(0.5, 0.5, 0.0);
    } else {
        t.first = 2 * i, t.count = 3;
        t.w = vec3(float(n - i) * oddScale, float(n) * oddScale, float(i + 1) * oddScale);
    }
    return t;
}

uint pyramidIndex(ivec3 dims, ivec3 c) { return uint(c.x + dims.x * (c.y + dims.y * c.z)); }

#endif
