// DensityPyramidLayout: where the levels of the Baseline's density pyramid live (CPU side of DensityPyramid, no
// Vulkan). Lin et al. 2021 read transmittance from coarse copies of the density grid (docs/baseline-notes.md):
// level 0 is the grid's active box, dense; level k >= 1 averages level k-1 per axis over 2 voxels (even size n'
// -> n'/2) or, for an odd size n' > 1, over 3 voxels with the weights (n - i, n, i + 1) / (2n + 1), n = (n' - 1) / 2
// (a size of 1 stays 1). Each level spans the whole level-0 box, so a level voxel is n0 / nk level-0 voxels wide.
// A conservative copy of every level has the same layout. Level 0 is the grid's active box grown by one voxel on
// every side: the trilinear density is non-zero up to one voxel outside the active box, and the conservative copy
// must cover that shell too (the release's stops at the active box).
//
// Level coordinates u: voxel centres at integers, u = (index - origin) / scale with `index` the density grid's
// index space (NanoVDB voxel centres at integers), so level 0 has origin = indexMin and scale = 1.
//
// The GPU table (std430 words, shaders/volume/DensityPyramid.glsl) heads the density buffer:
//   uint volumeCount, volumeStride (kPyramidVolumeWords), maxLevels (kPyramidMaxLevels), pad;
//   per volume: mat4 worldToIndex (column-major); uint levelCount, denseFrom, pad, pad;
//               kPyramidMaxLevels x { vec3 origin; uint densityOffset; vec3 scale; uint conservativeOffset;
//                                      ivec3 dims; float voxelWorld; }   // offsets in words, voxels x fastest
// Levels below denseFrom (only level 0 can be) are not stored: shaders read them through the NanoVDB grid.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scene/Math.h"

namespace ghost {

class NanoGrid;

constexpr uint32_t kPyramidMaxLevels = 8;
constexpr uint32_t kPyramidHeaderWords = 4;
constexpr uint32_t kPyramidLevelWords = 12;
constexpr uint32_t kPyramidVolumeWords = 20 + kPyramidMaxLevels * kPyramidLevelWords;

// The size of the next level along one axis.
uint32_t pyramidNextSize(uint32_t n);
// Level 0's first voxel (index space): the grid's active box minimum less one voxel.
int3 pyramidLevel0Min(const NanoGrid& grid);

struct PyramidLevel {
    int3 dims;
    float3 scale;          // level-0 voxels per voxel of this level, per axis
    float3 origin;         // index-space position of voxel (0, 0, 0)'s centre
    float voxelWorld = 0;  // mean world length of a voxel's edges (T~ steps are in these units)
    bool dense = false;    // stored in the pyramid buffers
    uint64_t densityOffset = 0, conservativeOffset = 0;  // words
    uint64_t voxelCount() const { return uint64_t(dims.x) * uint64_t(dims.y) * uint64_t(dims.z); }
};

struct PyramidVolume {
    std::string name;
    int3 indexMin;                     // level 0's first voxel: the active box's minimum less 1
    float4x4 worldToIndex;             // density grid, scene transform included (row-major, as NanoGrid)
    std::vector<PyramidLevel> levels;  // empty when the volume has no density
    uint32_t denseFrom = 0;
    bool animated = false;
};

// What the planner needs to know about one volume of a scene at one frame.
struct PyramidVolumeInput {
    std::string name;                   // for messages: "volumes[0] 'cloud'"
    const NanoGrid* density = nullptr;  // null: no density grid
    bool animated = false;              // a sequence: level 0 must stay dense (the previous frame's is read)
};

struct PyramidLayout {
    std::vector<PyramidVolume> volumes;
    uint64_t densityWords = 0;       // table + density levels
    uint64_t conservativeWords = 0;  // conservative levels
    // The table words described above (densityOffset and conservativeOffset already include the table).
    std::vector<uint32_t> table() const;
};

// Plans `levels` levels (at most kPyramidMaxLevels; fewer once every axis is 1 voxel) for each volume. Every
// level is dense unless the density or the conservative buffer would exceed maxBindingBytes: then the largest
// static volumes read level 0 through NanoVDB, one at a time. Throws ghost::Error naming `context`, the volume and
// the limit (`limitName`, e.g. "maxStorageBufferRange of 'llvmpipe'") when even that does not fit, or when an
// animated volume would have to give up its dense level 0.
PyramidLayout planDensityPyramid(const std::vector<PyramidVolumeInput>& volumes, uint32_t levels,
                                 uint64_t maxBindingBytes, const std::string& limitName, const std::string& context);

}  // namespace ghost
