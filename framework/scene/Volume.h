// Volume: one participating medium of a scene. A VolumeFrame is everything the GPU needs for one point in time
// (NanoVDB density / emission / temperature grids, the density's MajorantGrid, world bounds); a Volume owns the
// frame that is current and, for a file sequence, a VolumeSequence that loads frames ahead of the clock.
//
// Per-volume GPU constants (std430), one per volume, beside one storage buffer per grid:
//   struct VolumeGpuParams {
//     mat4 worldToIndex;          // density grid (or the first grid present) world -> index, column-major
//     vec3 albedo; float densityScale;
//     vec3 emissionColor; float emissionScale;
//     float anisotropy; float temperatureScale; float temperatureOffset; uint flags;  // kVolumeHas*
//     vec3 boundsMin; float majorantMax;  vec3 boundsMax; uint occupancyOffset;
//   };
#pragma once

#include <filesystem>
#include <memory>
#include <optional>

#include "scene/MajorantGrid.h"
#include "scene/NanoGrid.h"
#include "scene/SceneFile.h"

namespace ghost {

class VolumeSequence;

constexpr uint32_t kVolumeNoOccupancy = ~0u;  // VolumeGpuParams::occupancyOffset: no bits kept
constexpr uint32_t kVolumeHasDensity = 1, kVolumeHasEmission = 2, kVolumeHasTemperature = 4;  // VolumeGpuParams::flags

struct VolumeFrame {
    int frame = 0;  // frame number (0 for a single file)
    std::optional<NanoGrid> density, emission, temperature;
    std::optional<MajorantGrid> majorant;  // over the density grid's index space
    Bounds3f worldBounds;                  // union of the grids' world bounds (scene transform applied)
    double readSeconds = 0, convertSeconds = 0, majorantSeconds = 0;
};

struct VolumeLoadOptions {
    uint64_t maxGridBytes = uint64_t(128) << 20;  // the device's maxStorageBufferRange
    uint32_t majorantBrickSize = 4;  // voxels per majorant cell and axis (ghost-bench-pathtracer --levers: 4 beat 8 and 16)
    bool occupancyBits = true;  // keep the majorant's occupancy bits (MajorantGrid.h); false: the G-buffer reads the grid
    int prefetchFrames = 3;     // sequences: frames loaded ahead of the current one
    bool waitForFrames = false; // sequences: block in update() until the exact frame is ready (offline renders)
};

struct alignas(16) VolumeGpuParams {
    float4x4 worldToIndex;  // column-major (transposed) for GLSL
    float3 albedo;
    float densityScale;
    float3 emissionColor;
    float emissionScale;
    float anisotropy;
    float temperatureScale;
    float temperatureOffset;
    uint32_t flags;
    float3 boundsMin;
    float majorantMax;
    float3 boundsMax;
    // Word offset in gSceneMajorants of the density majorant's occupancy bits (MajorantGrid.h), or
    // kVolumeNoOccupancy; set by SceneGpu, which packs them.
    uint32_t occupancyOffset = ~0u;
};
static_assert(sizeof(VolumeGpuParams) == 144, "std430 layout");

// Loads the grids a VolumeDesc names from one file (frame number `frame` of a sequence).
std::shared_ptr<const VolumeFrame> loadVolumeFrame(const VolumeDesc& desc, int frame, const VolumeLoadOptions& options,
                                                   const std::string& context);

class Volume {
public:
    // Loads the first frame synchronously; a sequence then prefetches the following ones.
    Volume(const VolumeDesc& desc, const VolumeLoadOptions& options, const std::string& context);
    ~Volume();
    Volume(Volume&&) noexcept;
    Volume& operator=(Volume&&) noexcept;

    const VolumeDesc& desc() const { return mDesc; }
    // For interactive edits of the material (densityScale, albedo, anisotropy, emissionScale); report them with
    // SceneChanges::volumeParams so the GPU copy is refreshed.
    VolumeDesc& editableDesc() { return mDesc; }
    bool animated() const { return mDesc.isSequence && mDesc.frameCount() > 1; }
    // The frame number the clock asks for at `time` seconds (loops or holds the last frame).
    int frameAt(double time) const;
    // Makes the frame for `time` current when it is ready (or waits, with waitForFrames); true when it changed.
    bool update(double time);
    const VolumeFrame& frame() const { return *mFrame; }
    std::shared_ptr<const VolumeFrame> framePtr() const { return mFrame; }
    VolumeGpuParams gpuParams() const;

private:
    VolumeDesc mDesc;
    VolumeLoadOptions mOptions;
    std::shared_ptr<const VolumeFrame> mFrame;
    std::unique_ptr<VolumeSequence> mSequence;
};

}  // namespace ghost
