// DensityPyramid: builds the pyramid's copies on the GPU and keeps the previous frame's density copy.
#include "scene/DensityPyramid.h"

#include <filesystem>
#include <mutex>

#include "core/Error.h"
#include "core/Log.h"
#include "scene/SceneGpu.h"

namespace ghost {

namespace {

constexpr const char* kDensityName = "gDensityPyramid";
constexpr const char* kConservativeName = "gDensityPyramidConservative";
constexpr const char* kPreviousName = "gDensityPyramidPrevious";
constexpr uint32_t kBaseRun = 16;  // voxels along z per thread of DensityPyramidBase.comp (kRun)

gpu::ComputePipelinePtr kernel(const gpu::DevicePtr& device, const std::string& file) {
    return gpu::ComputePipeline::create(device, {std::filesystem::path(GHOST_SOURCE_DIR) / "framework/scene" / file},
                                        file);
}

// 1 / (2n + 1) per axis: the odd-size weights (n - i, n, i + 1) / (2n + 1) are multiplied on the GPU, where a
// division is not correctly rounded, so that a CPU twin gets the same bits.
float3 oddWeightScale(int3 n) {
    return {1.f / float(2 * n.x + 1), 1.f / float(2 * n.y + 1), 1.f / float(2 * n.z + 1)};
}

}  // namespace

DensityPyramid::DensityPyramid(gpu::DevicePtr device, const SceneGpu& scene, DensityPyramidOptions options)
    : mDevice(std::move(device)), mScene(&scene), mOptions(options) {
    if (mOptions.levels < 1 || mOptions.levels > kPyramidMaxLevels)
        fail("density pyramid: levels must be 1 to ", kPyramidMaxLevels, ", got ", mOptions.levels);
    mBase = kernel(mDevice, "DensityPyramidBase.comp");
    mDown = kernel(mDevice, "DensityPyramidDown.comp");
}

DensityPyramid::~DensityPyramid() = default;

std::shared_ptr<DensityPyramid> DensityPyramid::shared(gpu::DevicePtr device, const SceneGpu& scene, uint32_t levels) {
    static std::mutex mutex;
    static std::map<const SceneGpu*, std::weak_ptr<DensityPyramid>> registry;
    std::lock_guard<std::mutex> lock(mutex);
    for (auto it = registry.begin(); it != registry.end();)
        it = it->second.expired() ? registry.erase(it) : std::next(it);
    std::shared_ptr<DensityPyramid> p = registry[&scene].lock();
    if (!p) {
        DensityPyramidOptions o;
        o.levels = levels;
        p = std::make_shared<DensityPyramid>(std::move(device), scene, o);
        registry[&scene] = p;
    } else if (levels > p->levels()) {
        p->setLevels(levels);
    }
    return p;
}

void DensityPyramid::setLevels(uint32_t levels) {
    if (levels < 1 || levels > kPyramidMaxLevels)
        fail("density pyramid: levels must be 1 to ", kPyramidMaxLevels, ", got ", levels);
    if (levels != mOptions.levels) mOptions.levels = levels, mDirty = true;
}

bool DensityPyramid::update(gpu::CommandList& cmd, uint64_t frame) {
    if (frame == mLastFrame) return false;
    mLastFrame = frame;
    const auto& volumes = mScene->scene().volumes();
    bool changed = mBuiltFrames.size() != volumes.size();
    for (size_t i = 0; !changed && i < volumes.size(); ++i) changed = mBuiltFrames[i] != volumes[i].framePtr();
    if (!changed && !mDirty) {
        mPrevious = mCurrent;  // the previous frame saw the same grids
        return false;
    }
    // A new frame goes into the other density buffer, so the one the last frame read stays as its history.
    const bool swap = changed && !mBuiltFrames.empty();
    const uint32_t target = swap ? 1 - mCurrent : mCurrent;
    build(cmd, target);
    mPrevious = swap ? mCurrent : target;
    mCurrent = target;
    mBuiltFrames.clear();
    for (const Volume& v : volumes) mBuiltFrames.push_back(v.framePtr());
    mDirty = false;
    ++mBuilds;
    return true;
}

gpu::BufferPtr DensityPyramid::ensure(gpu::BufferPtr& buffer, uint64_t words, const char* name) {
    const uint64_t bytes = std::max<uint64_t>(16, 4 * words);
    if (!buffer || buffer->size() < bytes) buffer = mDevice->createBuffer({bytes, gpu::MemoryType::DeviceLocal, name});
    return buffer;
}

void DensityPyramid::build(gpu::CommandList& cmd, uint32_t target) {
    const Scene& scene = mScene->scene();
    const std::string context = "scene '" + scene.desc().sourceFile.string() + "'";
    std::vector<PyramidVolumeInput> inputs;
    for (size_t i = 0; i < scene.volumes().size(); ++i) {
        const Volume& v = scene.volumes()[i];
        const VolumeFrame& f = v.frame();
        inputs.push_back({"volumes[" + std::to_string(i) + "] '" + v.desc().name + "'",
                          f.density ? &*f.density : nullptr, v.animated()});
    }
    const uint64_t deviceLimit = mDevice->info().maxStorageBufferRange;
    const uint64_t limit = mOptions.maxBindingBytes ? std::min(mOptions.maxBindingBytes, deviceLimit) : deviceLimit;
    const std::string limitName = limit == deviceLimit ? "maxStorageBufferRange of '" + mDevice->info().name + "'"
                                                       : "the pyramid's maxBindingBytes";
    PyramidLayout layout = planDensityPyramid(inputs, mOptions.levels, limit, limitName, context);

    gpu::BufferPtr density = ensure(mDensity[target], layout.densityWords, "pyramid.density");
    gpu::BufferPtr conservative = ensure(mConservative, layout.conservativeWords, "pyramid.conservative");
    const std::vector<uint32_t> table = layout.table();
    cmd.uploadBuffer(*density, table.data(), table.size() * 4);

    cmd.beginLabel("DensityPyramid");
    for (uint32_t v = 0; v < layout.volumes.size(); ++v) {
        const PyramidVolume& vol = layout.volumes[v];
        if (vol.levels.empty()) continue;
        // The first stored level from the NanoVDB grid: level 0 copied, then its conservative copy filled from
        // the dense copy; or level 1 averaged straight from NanoVDB (stage 2) when level 0 stays there.
        const PyramidLevel& first = vol.levels[vol.denseFrom];
        for (uint32_t stage : vol.denseFrom == 0 ? std::vector<uint32_t>{0u, 1u} : std::vector<uint32_t>{2u}) {
            gpu::ShaderVars base(mBase);
            mScene->bind(base);
            base["gPyramidDensity"] = density;
            base["gPyramidConservative"] = conservative;
            base["pc"]["indexMin"] = vol.indexMin;
            base["pc"]["volume"] = v;
            base["pc"]["dims0"] = vol.levels[0].dims;
            base["pc"]["densityOffset"] = uint32_t(first.densityOffset);
            base["pc"]["dims"] = first.dims;
            base["pc"]["conservativeOffset"] = uint32_t(first.conservativeOffset);
            base["pc"]["oddWeightScale"] = oddWeightScale(first.dims);
            base["pc"]["fillScale"] = 1.f / 27.f;
            base["pc"]["stage"] = stage;
            cmd.dispatchThreads(base, uint32_t(first.dims.x), uint32_t(first.dims.y),
                                (uint32_t(first.dims.z) + kBaseRun - 1) / kBaseRun);
        }
        // Then each level from the one before it, both copies in one dispatch.
        for (size_t k = vol.denseFrom + 1; k < vol.levels.size(); ++k) {
            const PyramidLevel& in = vol.levels[k - 1];
            const PyramidLevel& out = vol.levels[k];
            gpu::ShaderVars down(mDown);
            down["gPyramidDensity"] = density;
            down["gPyramidConservative"] = conservative;
            down["pc"]["dimsIn"] = in.dims;
            down["pc"]["densityIn"] = uint32_t(in.densityOffset);
            down["pc"]["dimsOut"] = out.dims;
            down["pc"]["densityOut"] = uint32_t(out.densityOffset);
            down["pc"]["oddWeightScale"] = oddWeightScale(out.dims);
            down["pc"]["conservativeIn"] = uint32_t(in.conservativeOffset);
            down["pc"]["conservativeOut"] = uint32_t(out.conservativeOffset);
            cmd.dispatchThreads(down, uint32_t(out.dims.x), uint32_t(out.dims.y), uint32_t(out.dims.z));
        }
    }
    cmd.endLabel();
    mLayout[target] = std::move(layout);
    log::debug(context, ": density pyramid built (", bytes(), " bytes, history ", historyBytes(), ")");
}

void DensityPyramid::bind(gpu::ShaderVars& vars) const {
    GHOST_ASSERT(mDensity[mCurrent], "DensityPyramid::bind before the first update()");
    if (vars.has(kDensityName)) vars[kDensityName] = mDensity[mCurrent];
    if (vars.has(kConservativeName)) vars[kConservativeName] = mConservative;
    if (vars.has(kPreviousName)) vars[kPreviousName] = mDensity[mPrevious];
}

gpu::BufferPtr DensityPyramid::buffer(PyramidCopy copy) const {
    switch (copy) {
        case PyramidCopy::Density:
            return mDensity[mCurrent];
        case PyramidCopy::Conservative:
            return mConservative;
        case PyramidCopy::PreviousDensity:
            return mDensity[mPrevious];
    }
    return nullptr;
}

uint64_t DensityPyramid::bytes() const {
    return (mDensity[mCurrent] ? mDensity[mCurrent]->size() : 0) + (mConservative ? mConservative->size() : 0);
}

uint64_t DensityPyramid::historyBytes() const {
    const gpu::BufferPtr& other = mDensity[1 - mCurrent];
    return other ? other->size() : 0;
}

std::map<std::string, double> DensityPyramid::metrics() const {
    return {{"pyramidBytes", double(bytes())},
            {"pyramidHistoryBytes", double(historyBytes())},
            {"pyramidBuilds", double(mBuilds)}};
}

}  // namespace ghost
