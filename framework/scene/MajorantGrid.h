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
    // An all-`outside` grid covering the active box [indexMin, indexMax] (inclusive) widened for trilinear lookups.
    MajorantGrid(int3 indexMin, int3 indexMax, uint32_t brickSize, float background);

    // Raises the majorant of every cell whose widened footprint meets the inclusive voxel box [lo, hi].
    void addValue(int3 lo, int3 hi, float value);

    const MajorantGridHeader& header() const { return mHeader; }
    const std::vector<float>& cells() const { return mCells; }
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
};

}  // namespace ghost
