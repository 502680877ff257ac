// Volume: grids of one medium per frame, and the clock that picks the frame.
#include "scene/Volume.h"

#include <cmath>

#include "core/Error.h"
#include "core/Log.h"
#include "scene/VdbFile.h"
#include "scene/VolumeSequence.h"

namespace ghost {

std::shared_ptr<const VolumeFrame> loadVolumeFrame(const VolumeDesc& desc, int frame, const VolumeLoadOptions& options,
                                                   const std::string& context) {
    // Ask for the grids the description names, in a fixed order.
    std::vector<std::string> names;
    for (const std::string* g : {&desc.densityGrid, &desc.emissionGrid, &desc.temperatureGrid})
        if (!g->empty() && std::find(names.begin(), names.end(), *g) == names.end()) names.push_back(*g);

    VdbLoadOptions vdb;
    vdb.maxGridBytes = options.maxGridBytes;
    vdb.majorantGrid = desc.densityGrid;
    vdb.majorantBrickSize = options.majorantBrickSize;
    vdb.occupancyBits = options.occupancyBits;
    vdb.context = context;
    VdbLoadResult loaded = loadVdbGrids(desc.framePath(frame), names, vdb);

    auto out = std::make_shared<VolumeFrame>();
    out->frame = frame;
    out->readSeconds = loaded.readSeconds;
    out->convertSeconds = loaded.convertSeconds;
    out->majorantSeconds = loaded.majorantSeconds;
    out->majorant = std::move(loaded.majorant);
    const float4x4 sceneTransform = desc.transform.matrix();
    auto take = [&](const std::string& name) -> std::optional<NanoGrid> {
        if (name.empty()) return std::nullopt;
        for (const NanoGrid& g : loaded.grids)
            if (g.name() == name) {
                NanoGrid grid = g;
                grid.setIndexToWorld(sceneTransform * g.indexToWorld());
                out->worldBounds.expand(grid.worldBounds());
                return grid;
            }
        GHOST_ASSERT(false, "grid ", name, " was loaded");
        return std::nullopt;
    };
    out->density = take(desc.densityGrid);
    out->emission = take(desc.emissionGrid);
    out->temperature = take(desc.temperatureGrid);
    if (out->density && !out->majorant) {
        // An empty density grid: a one-cell zero majorant keeps the GPU side uniform.
        out->majorant = MajorantGrid({0, 0, 0}, {0, 0, 0}, options.majorantBrickSize, 0.f, options.occupancyBits);
    }
    return out;
}

Volume::Volume(const VolumeDesc& desc, const VolumeLoadOptions& options, const std::string& context)
    : mDesc(desc), mOptions(options) {
    mFrame = loadVolumeFrame(mDesc, mDesc.firstFrame, mOptions, context);
    if (animated()) {
        VolumeDesc d = mDesc;
        VolumeLoadOptions o = mOptions;
        mSequence = std::make_unique<VolumeSequence>(
            [d, o, context](int frame) { return loadVolumeFrame(d, frame, o, context); }, mDesc.firstFrame,
            mDesc.lastFrame, mDesc.loop, mOptions.prefetchFrames);
        mSequence->insert(mDesc.firstFrame, mFrame);
        mSequence->request(mDesc.firstFrame, false);  // start prefetching
    }
}

Volume::~Volume() = default;
Volume::Volume(Volume&&) noexcept = default;
Volume& Volume::operator=(Volume&&) noexcept = default;

int Volume::frameAt(double time) const {
    if (!animated()) return mDesc.firstFrame;
    const int count = mDesc.frameCount();
    long long i = (long long)std::floor(std::max(time, 0.0) * double(mDesc.fps));
    i = mDesc.loop ? i % count : std::min<long long>(i, count - 1);
    return mDesc.firstFrame + int(i);
}

bool Volume::update(double time) {
    if (!animated()) return false;
    const int want = frameAt(time);
    if (mFrame && mFrame->frame == want) {
        mSequence->request(want, false);  // keep the prefetch window moving
        return false;
    }
    std::shared_ptr<const VolumeFrame> f = mSequence->request(want, mOptions.waitForFrames);
    if (!f) {
        log::debug("volume '", mDesc.name, "': frame ", want, " not ready, keeping frame ", mFrame->frame);
        return false;
    }
    mFrame = std::move(f);
    return true;
}

VolumeGpuParams Volume::gpuParams() const {
    VolumeGpuParams p{};
    const VolumeFrame& f = *mFrame;
    const NanoGrid* ref = f.density ? &*f.density : (f.emission ? &*f.emission : (f.temperature ? &*f.temperature : nullptr));
    p.worldToIndex = ref ? ref->worldToIndex().transposed() : float4x4::identity();
    p.albedo = mDesc.albedo;
    p.densityScale = mDesc.densityScale;
    p.emissionColor = mDesc.emissionColor;
    p.emissionScale = mDesc.emissionScale;
    p.anisotropy = mDesc.anisotropy;
    p.temperatureScale = mDesc.temperatureScale;
    p.temperatureOffset = mDesc.temperatureOffset;
    p.flags = (f.density ? kVolumeHasDensity : 0) | (f.emission ? kVolumeHasEmission : 0) |
              (f.temperature ? kVolumeHasTemperature : 0);
    p.boundsMin = f.worldBounds.pMin;
    p.boundsMax = f.worldBounds.pMax;
    p.majorantMax = f.majorant ? f.majorant->maxValue() * mDesc.densityScale : 0.f;
    return p;
}

}  // namespace ghost
