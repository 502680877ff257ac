#version 460
// DensityPyramidBase: the first stored level of one volume's density pyramid, from the scene's NanoVDB density grid
// (framework/scene/DensityPyramid.h), in one of three stages:
//   0: level 0, a copy of the box (negative values as 0);
//   1: the conservative level 0 from that dense copy: a voxel's own value, or, when that is 0, the sum of its 3x3x3
//      neighbourhood inside the box times 1/27 (Lin et al.'s conservative grid, docs/baseline-notes.md);
//   2: level 1 straight from NanoVDB when level 0 stays there: the average of its level-0 voxels, and of their
//      conservative values (computed the same way from a window of NanoVDB values).
// A thread handles a run of kRun voxels along z (lavapipe pays per workgroup; a run reuses the NanoVDB accessor's
// leaf and, in stage 1, the 3x3 neighbourhood slabs it shares with the next voxel); neighbouring lanes take
// neighbouring x.
#include "volume/NanoVDB.glsl"
#include "DensityPyramidBuild.glsl"

const int kRun = 16;

layout(local_size_x = 16, local_size_y = 8, local_size_z = 1) in;
layout(push_constant) uniform Push {
    ivec3 indexMin; uint volume;          // level 0's first voxel (index space)
    ivec3 dims0; uint densityOffset;      // level 0 size; where the output level starts (words)
    ivec3 dims; uint conservativeOffset;  // output level size
    vec3 oddWeightScale; float fillScale; // 1 / (2 dims + 1) per axis; 1 / 27
    uint stage;
} pc;

bool insideLevel0(ivec3 c) { return all(greaterThanEqual(c, ivec3(0))) && all(lessThan(c, pc.dims0)); }

// Stage 1: the 3x3 slab of dense level-0 values at z = c.z around (c.x, c.y), y outer, x inner.
float denseSlab(ivec3 c) {
    precise float sum = 0.0;
    for (int n = 0; n < 9; ++n) {
        ivec3 q = ivec3(c.x + n % 3 - 1, c.y + n / 3 - 1, c.z);
        if (insideLevel0(q)) sum += gPyramidDensity.values[pc.densityOffset + pyramidIndex(pc.dims0, q)];
    }
    return sum;
}

// Stage 2: level 1 voxel o from a window of NanoVDB values around the level-0 voxels it averages.
void levelOneFromNano(NanoAccessor acc, ivec3 o, out float density, out float conservative) {
    PyramidTaps tx = pyramidTaps(pc.dims0.x, pc.dims.x, o.x, pc.oddWeightScale.x);
    PyramidTaps ty = pyramidTaps(pc.dims0.y, pc.dims.y, o.y, pc.oddWeightScale.y);
    PyramidTaps tz = pyramidTaps(pc.dims0.z, pc.dims.z, o.z, pc.oddWeightScale.z);
    float win[125];  // (count + 2)^3 values, 0 outside the box
    ivec3 lo = ivec3(tx.first, ty.first, tz.first) - 1;
    ivec3 size = ivec3(tx.count, ty.count, tz.count) + 2;
    for (int z = 0; z < size.z; ++z)
        for (int y = 0; y < size.y; ++y)
            for (int x = 0; x < size.x; ++x) {
                ivec3 c = lo + ivec3(x, y, z);
                win[x + 5 * (y + 5 * z)] = insideLevel0(c) ? max(nanoValue(acc, pc.indexMin + c), 0.0) : 0.0;
            }
    // Weighted sums over the taps, z outermost, x innermost; the fill sums slabs z - 1, z, z + 1 as stage 1.
    precise float d0 = 0.0, c0 = 0.0;
    for (int k = 0; k < tz.count; ++k)
        for (int j = 0; j < ty.count; ++j)
            for (int i = 0; i < tx.count; ++i) {
                precise float w = tx.w[i] * ty.w[j] * tz.w[k];
                float d = win[(i + 1) + 5 * ((j + 1) + 5 * (k + 1))];
                precise float c = d;
                if (d == 0.0) {
                    precise float sum = 0.0;
                    for (int dz = 0; dz < 3; ++dz) {
                        precise float slab = 0.0;
                        for (int n = 0; n < 9; ++n) slab += win[(i + n % 3) + 5 * ((j + n / 3) + 5 * (k + dz))];
                        sum += slab;
                    }
                    c = sum * pc.fillScale;
                }
                d0 += d * w;
                c0 += c * w;
            }
    density = d0, conservative = c0;
}

void main() {
    ivec3 first = ivec3(gl_GlobalInvocationID) * ivec3(1, 1, kRun);
    if (any(greaterThanEqual(first, pc.dims))) return;
    NanoAccessor acc = nanoAccessor(gSceneVolumes.volumes[pc.volume].densityGrid);
    float previous = 0.0, current = 0.0, next = 0.0;  // stage 1: slabs at z - 1, z, z + 1
    if (pc.stage == 1u) current = denseSlab(first - ivec3(0, 0, 1)), next = denseSlab(first);
    for (int r = 0; r < kRun && first.z + r < pc.dims.z; ++r) {
        ivec3 o = first + ivec3(0, 0, r);
        uint at = pyramidIndex(pc.dims, o);
        if (pc.stage == 0u) {
            gPyramidDensity.values[pc.densityOffset + at] = max(nanoValue(acc, pc.indexMin + o), 0.0);
        } else if (pc.stage == 1u) {
            previous = current, current = next, next = denseSlab(o + ivec3(0, 0, 1));
            float d = gPyramidDensity.values[pc.densityOffset + at];
            if (d == 0.0) {
                precise float sum = 0.0;
                sum += previous;
                sum += current;
                sum += next;
                d = sum * pc.fillScale;
            }
            gPyramidConservative.values[pc.conservativeOffset + at] = d;
        } else {
            float density, conservative;
            levelOneFromNano(acc, o, density, conservative);
            gPyramidDensity.values[pc.densityOffset + at] = density;
            gPyramidConservative.values[pc.conservativeOffset + at] = conservative;
        }
    }
}
