// MajorantGrid: per-brick maxima widened by one voxel.
#include "scene/MajorantGrid.h"

#include <algorithm>
#include <cmath>

#include "core/Error.h"

namespace ghost {

namespace {
int floorDiv(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }
}  // namespace

MajorantGrid::MajorantGrid(int3 indexMin, int3 indexMax, uint32_t brickSize, float background) {
    GHOST_ASSERT(brickSize >= 2, "brick size must be at least 2 voxels");
    mHeader.brickSize = brickSize;
    mHeader.outside = std::max(background, 0.f);
    for (int a = 0; a < 3; ++a) {
        GHOST_ASSERT(indexMax[a] >= indexMin[a], "empty active box");
        mHeader.origin[a] = indexMin[a] - 1;
        int extent = indexMax[a] + 1 - mHeader.origin[a];  // continuous length to cover
        mHeader.dims[a] = uint32_t(floorDiv(extent + int(brickSize) - 1, int(brickSize)));
        if (mHeader.dims[a] * brickSize == uint32_t(extent)) ++mHeader.dims[a];  // include the far face itself
    }
    mCells.assign(size_t(mHeader.dims[0]) * mHeader.dims[1] * mHeader.dims[2], mHeader.outside);
}

void MajorantGrid::addValue(int3 lo, int3 hi, float value) {
    if (!(value > mHeader.outside)) return;
    const int B = int(mHeader.brickSize);
    int cLo[3], cHi[3];
    for (int a = 0; a < 3; ++a) {
        // Cell c's lookups touch voxels [o + cB, o + (c+1)B]; widened by one: [o + cB - 1, o + (c+1)B + 1].
        cLo[a] = std::max(0, floorDiv(lo[a] - 1 - mHeader.origin[a] + B - 1, B) - 1);
        cHi[a] = std::min(int(mHeader.dims[a]) - 1, floorDiv(hi[a] + 1 - mHeader.origin[a], B));
        if (cLo[a] > cHi[a]) return;
    }
    for (int z = cLo[2]; z <= cHi[2]; ++z)
        for (int y = cLo[1]; y <= cHi[1]; ++y)
            for (int x = cLo[0]; x <= cHi[0]; ++x) {
                float& cell = mCells[cellIndex(x, y, z)];
                cell = std::max(cell, value);
            }
}

float MajorantGrid::lookup(float3 p) const {
    if (mCells.empty()) return mHeader.outside;
    int c[3];
    for (int a = 0; a < 3; ++a) {
        float local = (p[a] - float(mHeader.origin[a])) / float(mHeader.brickSize);
        if (!(local >= 0.f) || local >= float(mHeader.dims[a])) return mHeader.outside;
        c[a] = std::min(int(local), int(mHeader.dims[a]) - 1);
    }
    return mCells[cellIndex(c[0], c[1], c[2])];
}

float MajorantGrid::maxValue() const {
    float m = mHeader.outside;
    for (float v : mCells) m = std::max(m, v);
    return m;
}

}  // namespace ghost
