// MajorantGrid: per-brick maxima widened by one voxel.
#include "scene/MajorantGrid.h"

#include <algorithm>
#include <cmath>

#include "core/Error.h"

namespace ghost {

namespace {
int floorDiv(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }
}  // namespace

MajorantGrid::MajorantGrid(int3 indexMin, int3 indexMax, uint32_t brickSize, float background, bool occupancy) {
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
    // The occupancy bits describe values above 0 against an empty outside; with a non-zero background every
    // dual cell is occupied, and the walks read the grid instead.
    const size_t words = occupancyWordsPerRow() * size_t(mHeader.dims[1]) * brickSize * mHeader.dims[2] * brickSize;
    if (occupancy && mHeader.outside == 0.f && words * sizeof(uint32_t) <= kMaxOccupancyBytes) mOccupancy.assign(words, 0u);
}

const std::vector<uint32_t>& MajorantGrid::occupancy() const {
    GHOST_ASSERT(mOccupancyFinished, "finishOccupancy() was not called after the last addValue");
    return mOccupancy;
}

bool MajorantGrid::occupied(int3 d) const {
    GHOST_ASSERT(hasOccupancy(), "the grid keeps no occupancy bits");
    const int B = int(mHeader.brickSize);
    int l[3];
    for (int a = 0; a < 3; ++a) {
        l[a] = d[a] - mHeader.origin[a];
        if (l[a] < 0 || l[a] >= int(mHeader.dims[a]) * B) return false;
    }
    const size_t row = size_t(l[2]) * mHeader.dims[1] * B + size_t(l[1]);
    return (occupancy()[row * occupancyWordsPerRow() + size_t(l[0]) / 32u] >> (l[0] % 32)) & 1u;
}

// Sets the bits of the voxels [lo, hi] (index space) that lie in the domain.
void MajorantGrid::markVoxels(int3 lo, int3 hi) {
    const int B = int(mHeader.brickSize);
    int l0[3], l1[3];
    for (int a = 0; a < 3; ++a) {
        l0[a] = std::max(lo[a] - mHeader.origin[a], 0);
        l1[a] = std::min(hi[a] - mHeader.origin[a], int(mHeader.dims[a]) * B - 1);
        if (l0[a] > l1[a]) return;
    }
    const size_t wpr = occupancyWordsPerRow(), ny = size_t(mHeader.dims[1]) * B;
    for (int z = l0[2]; z <= l1[2]; ++z)
        for (int y = l0[1]; y <= l1[1]; ++y) {
            uint32_t* row = mOccupancy.data() + (size_t(z) * ny + size_t(y)) * wpr;
            for (int x = l0[0]; x <= l1[0];) {
                const int bit = x % 32, n = std::min(32 - bit, l1[0] - x + 1);
                row[x / 32] |= (n == 32 ? ~0u : ((1u << n) - 1u)) << bit;
                x += n;
            }
        }
    mOccupancyFinished = false;
}

// Voxel bits -> dual-cell bits: dual cell l is occupied when voxel l + o is, for some o in {0,1}^3. Along x a word
// takes its own bits shifted down by one and the next word's lowest bit; along y and z a row takes the next row's
// (every step reads only what it has not written yet).
void MajorantGrid::finishOccupancy() {
    if (mOccupancyFinished) return;
    const size_t wpr = occupancyWordsPerRow(), ny = size_t(mHeader.dims[1]) * mHeader.brickSize,
                 nz = size_t(mHeader.dims[2]) * mHeader.brickSize;
    uint32_t* w = mOccupancy.data();
    for (size_t r = 0; r < ny * nz; ++r) {
        uint32_t* row = w + r * wpr;
        for (size_t i = 0; i < wpr; ++i) row[i] |= (row[i] >> 1) | (i + 1 < wpr ? row[i + 1] << 31 : 0u);
    }
    for (size_t z = 0; z < nz; ++z)
        for (size_t y = 0; y + 1 < ny; ++y) {
            uint32_t* row = w + (z * ny + y) * wpr;
            const uint32_t* next = row + wpr;
            for (size_t i = 0; i < wpr; ++i) row[i] |= next[i];
        }
    for (size_t z = 0; z + 1 < nz; ++z) {
        uint32_t* plane = w + z * ny * wpr;
        const uint32_t* next = plane + ny * wpr;
        for (size_t i = 0; i < ny * wpr; ++i) plane[i] |= next[i];
    }
    mOccupancyFinished = true;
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
    if (!mOccupancy.empty() && value > 0.f) markVoxels(lo, hi);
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
