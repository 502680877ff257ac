// NanoGrid: NanoVDB float grid in a host buffer, with CPU lookups.
#include "scene/NanoGrid.h"

#include <nanovdb/NanoVDB.h>

#include "core/Error.h"

namespace ghost {

namespace {
const nanovdb::NanoGrid<float>* asGrid(const uint8_t* data) {
    GHOST_ASSERT(data, "empty NanoGrid");
    return reinterpret_cast<const nanovdb::NanoGrid<float>*>(data);
}
}  // namespace

NanoGrid::NanoGrid(std::string name, std::shared_ptr<void> handle, const uint8_t* data, uint64_t size)
    : mName(std::move(name)), mHandle(std::move(handle)), mData(data), mSize(size) {
    GHOST_ASSERT(nanovdb::isValid(data), "NanoVDB buffer not 32-byte aligned");
    GHOST_ASSERT(asGrid(data)->gridType() == nanovdb::GridType::Float, "NanoGrid expects a float grid");
    const nanovdb::Map& map = asGrid(data)->map();
    // nanovdb::Map holds the index->world 3x3 (column-vector convention, row-major mMatF) and translation mVecF.
    float4x4 m;
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) m.m[r][c] = float(map.mMatD[r * 3 + c]);
        m.m[r][3] = float(map.mVecD[r]);
    }
    setIndexToWorld(m);
}

void NanoGrid::setIndexToWorld(const float4x4& m) {
    mIndexToWorld = m;
    mWorldToIndex = m.inverse();
}

uint64_t NanoGrid::activeVoxelCount() const { return asGrid(mData)->activeVoxelCount(); }
int3 NanoGrid::indexMin() const {
    auto b = asGrid(mData)->indexBBox();
    return {b.min()[0], b.min()[1], b.min()[2]};
}
int3 NanoGrid::indexMax() const {
    auto b = asGrid(mData)->indexBBox();
    return {b.max()[0], b.max()[1], b.max()[2]};
}
float NanoGrid::minValue() const { return asGrid(mData)->tree().root().minimum(); }
float NanoGrid::maxValue() const { return asGrid(mData)->tree().root().maximum(); }
float NanoGrid::background() const { return asGrid(mData)->tree().background(); }
float3 NanoGrid::voxelSize() const {
    auto v = asGrid(mData)->voxelSize();
    return {float(v[0]), float(v[1]), float(v[2])};
}

Bounds3f NanoGrid::worldBounds() const {
    if (activeVoxelCount() == 0) return {};
    int3 lo = indexMin(), hi = indexMax();
    Bounds3f index{{float(lo.x - 1), float(lo.y - 1), float(lo.z - 1)},
                   {float(hi.x + 1), float(hi.y + 1), float(hi.z + 1)}};
    return transformBounds(mIndexToWorld, index);
}

float NanoGrid::value(int3 ijk) const {
    auto acc = asGrid(mData)->getAccessor();
    return acc.getValue(nanovdb::Coord(ijk.x, ijk.y, ijk.z));
}

float NanoGrid::sampleTrilinear(float3 p) const {
    auto acc = asGrid(mData)->getAccessor();
    float3 base{std::floor(p.x), std::floor(p.y), std::floor(p.z)};
    float3 f = p - base;
    int x = int(base.x), y = int(base.y), z = int(base.z);
    auto v = [&](int dx, int dy, int dz) { return acc.getValue(nanovdb::Coord(x + dx, y + dy, z + dz)); };
    // Interpolate along x, then y, then z.
    float c00 = v(0, 0, 0) * (1 - f.x) + v(1, 0, 0) * f.x;
    float c10 = v(0, 1, 0) * (1 - f.x) + v(1, 1, 0) * f.x;
    float c01 = v(0, 0, 1) * (1 - f.x) + v(1, 0, 1) * f.x;
    float c11 = v(0, 1, 1) * (1 - f.x) + v(1, 1, 1) * f.x;
    float c0 = c00 * (1 - f.y) + c10 * f.y;
    float c1 = c01 * (1 - f.y) + c11 * f.y;
    return c0 * (1 - f.z) + c1 * f.z;
}

}  // namespace ghost
