#version 460
// DensityPyramidBase: the first stored level of one volume's density pyramid, straight from the scene's NanoVDB
// density grid (framework/scene/DensityPyramid.h): level 0 (a copy of the active box, negative values as 0) or, when
// level 0 stays in NanoVDB, level 1 (the average of its level-0 voxels). The conservative copy averages the
// conservative level-0 values: a voxel's own value, or, when that is 0, the sum of the positive values of its 3x3x3
// neighbourhood inside the box times 1/27 (Lin et al.'s conservative grid, docs/baseline-notes.md).
#include "volume/NanoVDB.glsl"
#include "DensityPyramidBuild.glsl"

layout(local_size_x = 4, local_size_y = 4, local_size_z = 4) in;
layout(push_constant) uniform Push {
    ivec3 indexMin; uint volume;          // level 0: the active box starts here (index space)
    ivec3 dims0; uint densityOffset;      // level 0 size; where the output level starts (words)
    ivec3 dims; uint conservativeOffset;  // output level size
    vec3 oddWeightScale; float fillScale; // 1 / (2 dims + 1) per axis; 1 / 27
} pc;

void main() {
    ivec3 o = ivec3(gl_GlobalInvocationID);
    if (any(greaterThanEqual(o, pc.dims))) return;
    PyramidTaps tx = pyramidTaps(pc.dims0.x, pc.dims.x, o.x, pc.oddWeightScale.x);
    PyramidTaps ty = pyramidTaps(pc.dims0.y, pc.dims.y, o.y, pc.oddWeightScale.y);
    PyramidTaps tz = pyramidTaps(pc.dims0.z, pc.dims.z, o.z, pc.oddWeightScale.z);
    // The level-0 voxels averaged and their neighbours: a window of (count + 2)^3 values, 0 outside the box.
    NanoAccessor acc = nanoAccessor(gSceneVolumes.volumes[pc.volume].densityGrid);
    float win[125];
    ivec3 lo = ivec3(tx.first, ty.first, tz.first) - 1;
    ivec3 size = ivec3(tx.count, ty.count, tz.count) + 2;
    for (int z = 0; z < size.z; ++z)
        for (int y = 0; y < size.y; ++y)
            for (int x = 0; x < size.x; ++x) {
                ivec3 c = lo + ivec3(x, y, z);
                bool inside = all(greaterThanEqual(c, ivec3(0))) && all(lessThan(c, pc.dims0));
                win[x + 5 * (y + 5 * z)] = inside ? max(nanoValue(acc, pc.indexMin + c), 0.0) : 0.0;
            }
    // Weighted sums over the taps, z outermost, x innermost.
    precise float density = 0.0, conservative = 0.0;
    for (int k = 0; k < tz.count; ++k)
        for (int j = 0; j < ty.count; ++j)
            for (int i = 0; i < tx.count; ++i) {
                precise float w = tx.w[i] * ty.w[j] * tz.w[k];
                float d = win[(i + 1) + 5 * ((j + 1) + 5 * (k + 1))];
                precise float c = d;
                if (d == 0.0) {
                    precise float sum = 0.0;
                    for (int dz = 0; dz < 3; ++dz)
                        for (int dy = 0; dy < 3; ++dy)
                            for (int dx = 0; dx < 3; ++dx) sum += win[(i + dx) + 5 * ((j + dy) + 5 * (k + dz))];
                    c = sum * pc.fillScale;
                }
                density += d * w;
                conservative += c * w;
            }
    uint at = pyramidIndex(pc.dims, o);
    gPyramidDensity.values[pc.densityOffset + at] = density;
    gPyramidConservative.values[pc.conservativeOffset + at] = conservative;
}
