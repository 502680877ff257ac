// DensityPyramid: the Baseline's coarse density grids on the GPU (Lin et al. 2021; docs/baseline-notes.md): for
// every volume of a scene, average mip levels of its density grid and a conservative copy of each level (zero
// voxels next to density filled at level 0, then averaged), laid out by DensityPyramidLayout, plus the previous
// rendered frame's density levels for temporal MIS. Built with compute kernels (DensityPyramidBase.comp from the
// scene's NanoVDB grid, DensityPyramidDown.comp level by level) when the scene loads and whenever an animated
// volume's frame changes. Shaders read it through shaders/volume/DensityPyramid.glsl (descriptor set 2).
//
//   auto pyramid = DensityPyramid::shared(device, sceneGpu, 4);    // one per scene, shared by the passes
//   per frame, in execute(): pyramid->update(*ctx.cmd, ctx.globalFrame);
//   pyramid->bind(vars);                                           // gDensityPyramid* the kernel declares
//   metrics: pyramid->bytes(), pyramid->historyBytes()
//
// It lives with SceneGpu (not in a pass) because it is scene data, the same for each of the four Baseline passes
// that read it; its kernels sit beside it for the same reason a pass's do. History: the previous frame's density
// copy is a second buffer the two swap when a volume's frame changes; on a frame without a change (and for static
// scenes, always) the previous copy is the current one, so static scenes hold no history memory. The previous
// frame's conservative copy is not kept (as in the release, nothing reads it).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gpu/Gpu.h"
#include "scene/DensityPyramidLayout.h"

namespace ghost {

class SceneGpu;
struct VolumeFrame;

// Which copy a shader reads (GLSL kPyramidDensity, kPyramidConservative, kPyramidPreviousDensity).
enum class PyramidCopy : uint32_t { Density = 0, Conservative = 1, PreviousDensity = 2 };

struct DensityPyramidOptions {
    uint32_t levels = 4;           // levels 0..levels-1 (the release's scripts use 4 to 7)
    uint64_t maxBindingBytes = 0;  // largest storage buffer; 0: the device's maxStorageBufferRange
};

class DensityPyramid {
public:
    DensityPyramid(gpu::DevicePtr device, const SceneGpu& scene, DensityPyramidOptions options = {});
    ~DensityPyramid();
    DensityPyramid(const DensityPyramid&) = delete;
    DensityPyramid& operator=(const DensityPyramid&) = delete;

    // The instance the passes rendering one SceneGpu share (made on first use; its level count grows to the
    // largest any caller asks for).
    static std::shared_ptr<DensityPyramid> shared(gpu::DevicePtr device, const SceneGpu& scene, uint32_t levels);

    // Records a rebuild into `cmd` when a volume's frame changed since the last rendered frame, or on the first
    // call, or after setLevels; returns true then. `frame` numbers rendered frames: further calls with the same
    // number do nothing, so every pass of a frame may call it. Throws ghost::Error (naming the scene, the volume
    // and the limit) when the levels do not fit one storage buffer.
    bool update(gpu::CommandList& cmd, uint64_t frame);
    // Binds the buffers of descriptor set 2 that the kernel declares (shaders/volume/DensityPyramid.glsl names).
    void bind(gpu::ShaderVars& vars) const;

    // Rebuilds on the next update even if nothing changed (tools and benchmarks).
    void markDirty() { mDirty = true; }
    uint32_t levels() const { return mOptions.levels; }
    void setLevels(uint32_t levels);
    // The layout of the current frame's copies, and of the previous frame's density copy.
    const PyramidLayout& layout() const { return mLayout[mCurrent]; }
    const PyramidLayout& previousLayout() const { return mLayout[mPrevious]; }
    // The buffer a copy lives in (tests and tools).
    gpu::BufferPtr buffer(PyramidCopy copy) const;
    // Device memory of the current copies (density and conservative), and of the previous frame's density copy
    // (0 while no animated volume has changed frame). A pass reports both in its metrics.
    uint64_t bytes() const;
    uint64_t historyBytes() const;
    // "pyramidBytes", "pyramidHistoryBytes", "pyramidBuilds" (rebuilds since construction).
    std::map<std::string, double> metrics() const;

private:
    void build(gpu::CommandList& cmd, uint32_t target);
    gpu::BufferPtr ensure(gpu::BufferPtr& buffer, uint64_t words, const char* name);

    gpu::DevicePtr mDevice;
    const SceneGpu* mScene;
    DensityPyramidOptions mOptions;
    gpu::ComputePipelinePtr mBase, mDown;
    // Two density buffers (current and previous swap), one conservative buffer.
    gpu::BufferPtr mDensity[2], mConservative;
    PyramidLayout mLayout[2];
    uint32_t mCurrent = 0, mPrevious = 0;  // indices into mDensity / mLayout (equal: no change last frame)
    // The frame each volume was built from (held, so that a new frame can never reuse its address).
    std::vector<std::shared_ptr<const VolumeFrame>> mBuiltFrames;
    uint64_t mLastFrame = ~0ull;
    bool mDirty = true;
    uint64_t mBuilds = 0;
};

}  // namespace ghost
