// MajorantGrid: a coarse grid over a density grid's index space holding, per cell of brickSize^3 voxels, the
// maximum grid value that any nearest or trilinear lookup inside the cell can return (the cell's voxels widened
// by one voxel on every side). Multiply by densityScale for mu_bar. Built on load and for every animated frame.
//
// Cell (cx, cy, cz) covers the continuous index-space box origin + brickSize * [c, c + 1). The domain covers the
// active voxel box [indexMin - 1, indexMax + 1] (where trilinear lookups can be non-zero); outside it the
// majorant is `outside` (the grid background clamped to >= 0, normally 0).
//
// GPU layout (std430), uploaded as one storage buffer or an R32F 3D texture of dims:
//   struct MajorantGridHeader { ivec3 origin; uint brickSize; uvec3 dims; float outside; };  // 32 bytes
//   float cells[dims.x * dims.y * dims.z];  // x fastest, then y, then z
//
// Beside the maxima, the grid keeps where the trilinear density can be non-zero at all, one bit per dual cell (the
// cell between voxel centres d .. d + 1 in index space, where trilinear lookups read the 8 voxels d + {0,1}^3): the
// bit is set when one of those voxels holds a value above 0. Along a ray piece of positive length through a dual
// cell the trilinear density of non-negative values integrates to more than 0 exactly when the bit is set (inside
// the cell every corner's weight is positive), so "no density along a ray" needs no grid lookups
// (GBuffer.comp noDensityAlong). The bits cover the domain's dual cells d = origin + l, l in [0, n) with
// n = brickSize * dims, in rows along x: bit l.x % 32 of word (l.z n.y + l.y) occupancyWordsPerRow() + l.x / 32.
// addValue marks the voxels above 0 and finishOccupancy() widens them to the dual cells (word-wide shifts and
// ORs, so the bits cost the loader little beside the maxima). Kept only where the background is 0 and they take
// at most kMaxOccupancyBytes (else hasOccupancy() is false and a walk reads the grid).
#pragma once

#include <cstdint>
#include <vector>

#include "scene/Math.h"

namespace ghost {

struct MajorantGridHeader {
    int3 origin;
    uint32_t brickSize = 8;
    uint32_t dims[3] = {0, 0, 0};
    float outside = 0.f;
};
static_assert(sizeof(MajorantGridHeader) == 32, "std430 layout");

class MajorantGrid {
public:
    MajorantGrid() = default;
    // An all-`outside` grid covering the active box [indexMin, indexMax] (inclusive) widened for trilinear lookups;
    // with `occupancy`, also its occupancy bits where they can be kept (hasOccupancy).
    MajorantGrid(int3 indexMin, int3 indexMax, uint32_t brickSize, float background, bool occupancy = true);

    // Raises the majorant of every cell whose widened footprint meets the inclusive voxel box [lo, hi].
    void addValue(int3 lo, int3 hi, float value);

    const MajorantGridHeader& header() const { return mHeader; }
    const std::vector<float>& cells() const { return mCells; }
    // The dual cells' occupancy bits (above); empty when not kept. occupancy() and occupied() need
    // finishOccupancy() after the last addValue.
    bool hasOccupancy() const { return !mOccupancy.empty(); }
    const std::vector<uint32_t>& occupancy() const;
    uint32_t occupancyWordsPerRow() const { return (mHeader.dims[0] * mHeader.brickSize + 31u) / 32u; }
    void finishOccupancy();
    // Whether dual cell d (index space: the cell between voxel centres d .. d + 1) has a voxel above 0 among its 8
    // corners, from the bits (false outside the domain); requires hasOccupancy().
    bool occupied(int3 d) const;
    static constexpr size_t kMaxOccupancyBytes = size_t(32) << 20;  // a quarter of lavapipe's 128 MiB binding
    bool empty() const { return mCells.empty(); }
    uint32_t cellIndex(uint32_t x, uint32_t y, uint32_t z) const {
        return x + mHeader.dims[0] * (y + mHeader.dims[1] * z);
    }
    // The majorant at a continuous index-space position.
    float lookup(float3 indexPos) const;
    float maxValue() const;

private:
    MajorantGridHeader mHeader;
    std::vector<float> mCells;
    std::vector<uint32_t> mOccupancy;  // voxels above 0 until finishOccupancy(), then the dual cells
    bool mOccupancyFinished = true;
    void markVoxels(int3 lo, int3 hi);
};

}  // namespace ghost
