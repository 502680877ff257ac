// NanoGrid: one scalar volume grid in NanoVDB form (a float grid, "NanoGrid<float>"), in a single host buffer that
// is uploaded as-is as one storage buffer and read on the GPU through nanovdb/PNanoVDB.h. Also holds what the
// renderer needs about it (index-to-world transform, active box, value range) and CPU lookups for tests.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "scene/Math.h"

namespace ghost {

class NanoGrid {
public:
    NanoGrid() = default;
    // Takes ownership of a nanovdb::GridHandle<HostBuffer> (type-erased so this header stays light).
    NanoGrid(std::string name, std::shared_ptr<void> handle, const uint8_t* data, uint64_t size);

    const std::string& name() const { return mName; }
    bool valid() const { return mData != nullptr; }
    // The bytes to upload (32-byte aligned, NanoVDB's layout: GridData, TreeData, nodes...).
    const uint8_t* data() const { return mData; }
    uint64_t sizeBytes() const { return mSize; }

    // Read from the NanoVDB grid itself.
    uint64_t activeVoxelCount() const;
    int3 indexMin() const;  // active voxel box, inclusive
    int3 indexMax() const;
    float minValue() const;
    float maxValue() const;
    float background() const;
    float3 voxelSize() const;

    // The VDB grid's own index-to-world map, then the scene transform: index -> world.
    const float4x4& indexToWorld() const { return mIndexToWorld; }
    const float4x4& worldToIndex() const { return mWorldToIndex; }
    void setIndexToWorld(const float4x4& m);
    // World box outside which trilinear lookups are exactly the background: index box [min - 1, max + 1].
    Bounds3f worldBounds() const;

    // CPU lookups through nanovdb::ReadAccessor (voxel centers at integer index coordinates).
    float value(int3 ijk) const;
    float sampleTrilinear(float3 indexPos) const;
    // The nanovdb::NanoGrid<float>* (for tests and tools that include NanoVDB themselves).
    const void* nanoGridPointer() const { return mData; }

private:
    std::string mName;
    std::shared_ptr<void> mHandle;
    const uint8_t* mData = nullptr;
    uint64_t mSize = 0;
    float4x4 mIndexToWorld, mWorldToIndex;
};

}  // namespace ghost
