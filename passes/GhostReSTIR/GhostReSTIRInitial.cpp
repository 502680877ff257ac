#include "GhostReSTIRInitial.h"

#include <algorithm>

#include "core/Error.h"
#include "scene/DensityPyramid.h"
#include "scene/Scene.h"
#include "scene/SceneGpu.h"

namespace ghost::passes {

namespace {
const char* kReservoirs = "reservoirs";
const char* kPathScratch = "baselinePath";
// + the kept samples by reconnection index k (0, 2, 3, 4 or more) and by camera-segment shift (replay, to a medium
// vertex, through)
constexpr uint32_t kSampleStats = 5 + kCutReasons;
constexpr uint32_t kStatsCount = kSampleStats + 9;
}  // namespace

GhostReSTIRInitial::GhostReSTIRInitial(gpu::DevicePtr device, const Properties& props)
    : GhostPass(std::move(device), "GhostReSTIR-Initial", kStatsCount) {
    mPath.declare(mProperties, &mScene);
    mProperties.add("shift", mShift, {"hybrid", "replay", "reconnection"},
                    "shift mapping of the samples: replay the prefix and reconnect at the first rough pair past x_1"
                    " (hybrid), replay whole paths (replay), or reconnect at x_2 whatever the roughness"
                    " (reconnection); stored with each sample, so every reuse pass shifts it the same way");
    mProperties.add("cameraShift", mCameraShift, {"replay", "copy"},
                    "method ghost: how a shift traces the camera segment: replay delta tracking from the offset's camera ray, or keep"
                    " its end (copy: x_1 at the same distance along the offset's ray through forced nulls, or no real"
                    " collision; shaders/restir/GhostReservoir.glsl)");
    mProperties.add("nearField", mNearField,
                    "reconnect only across more than this distance (world units; unset: 1% of the scene's diagonal)")
        .range(0.0f, 1e6f);
    mProperties.add("maxAnisotropy", mMaxAbsG, "a medium vertex is rough when |g| is at most this").range(0.0f, 1.0f);
    mProperties.add("minRoughness", mMinRough, "a glossy surface vertex is rough from this roughness on (diffuse: always)")
        .range(0.0f, 1.0f);
    mBaseline.declare(mProperties, true, &mScene, false);
    mBaseline.bounceSource = &mPath.maxBounces;
    mBaseline
        .option(mProperties, "candidates", mCandidates, 4,
                "Baseline: distance samples per pixel (release mInitialM: 4)")
        .range(1, 16);
    mBaseline
        .option(mProperties, "starLevel", mStarLevel, 1,
                "Baseline: T* and distance sampling, conservative level (release: 1)")
        .range(0, 7);
    mBaseline.option(mProperties, "neeLevel", mNeeLevel, 2, "Baseline: candidates' shadow-ray T~ level (release: 2)")
        .range(0, 7);
    mBaseline
        .option(mProperties, "neeStep", mNeeStep, 1.5f,
                "Baseline: candidates' shadow-ray step in voxels (release: 1.5)")
        .range(0.05, 16.0)
        .slider(0.25, 4.0, true);
    mBaseline
        .option(mProperties, "pyramidLevels", mPyramidLevels, 4, "Baseline: density pyramid levels (release: 4 to 7)")
        .range(1, 8);
    mProperties
        .add("indirectLevel", mIndirectLevel,
             "Baseline: T* and distance sampling after a bounce, conservative level (default: starLevel + 1, "
             "the release's useCoarserGridForIndirectBounce)")
        .range(0, 7)
        .shownAs([this] { return double(indirectLevel()); })
        .visibleIf([this] { return mBaseline.baseline(); });
    mBaseline
        .option(mProperties, "rouletteFrom", mRouletteFrom, 3,
                "Baseline: Russian roulette in the medium from this vertex on (release: 3; 0: none)")
        .range(0, 1024);
    mProperties.read(props);
    mKernel = restir::createGhostKernel(mDevice, "Initial.comp");
}

graph::RenderPassReflection GhostReSTIRInitial::reflect(const graph::CompileData&) const {
    graph::RenderPassReflection r;
    r.addOutput(kReservoirs, "one reservoir per pixel (GhostReservoir or BaselineReservoir): this frame's candidate")
        .buffer(mBaseline.reservoirBytes());
    if (mBaseline.baseline())  // the bounces of the path being traced (BaselineReservoir's stride; head unused)
        r.addInternal(kPathScratch, "method baseline: per pixel, the bounces of the path being traced")
            .buffer(mBaseline.reservoirBytes());
    return r;
}

uint32_t GhostReSTIRInitial::maxBounces() const {
    return mBaseline.baseline() ? mBaseline.bounces() : mPath.maxBouncesFor(mScene);
}

uint32_t GhostReSTIRInitial::indirectLevel() const {
    if (mIndirectLevel) return *mIndirectLevel;
    const uint32_t levels = mPyramidLevels.value_or(4), star = mStarLevel.value_or(1);
    return std::max(star, std::min(star + 1, levels - 1));
}

uint32_t GhostReSTIRInitial::shiftMode() const {
    // shaders/restir/GhostReservoir.glsl kShiftHybrid, kShiftReplay, kShiftReconnection
    return mShift == "replay" ? 1u : mShift == "reconnection" ? 2u : 0u;
}

float GhostReSTIRInitial::nearField() const {
    if (mNearField) return *mNearField;
    if (!mScene) return 0.0f;
    const Bounds3f b = mScene->bounds();
    return b.empty() ? 0.0f : 0.01f * length(b.diagonal());
}

void GhostReSTIRInitial::execute(graph::RenderContext& ctx, const graph::RenderData& data) {
    if (mBaseline.baseline()) return executeBaseline(ctx, data);
    SceneGpu& sceneGpu = beginFrame(ctx);
    gpu::ShaderVars vars(mKernel);
    sceneGpu.bind(vars);
    vars["Reservoirs"] = data.buffer(kReservoirs);
    vars["Stats"] = mStats.buffer();
    vars["pc"]["frame"] = uint32_t(ctx.frame);
    vars["pc"]["seed"] = ctx.seed;
    vars["pc"]["maxBounces"] = maxBounces();
    vars["pc"]["misMode"] = mPath.misMode();
    vars["pc"]["shift"] = shiftMode();
    vars["pc"]["nearField"] = nearField();
    vars["pc"]["maxAbsG"] = mMaxAbsG;
    vars["pc"]["minRough"] = mMinRough;
    vars["pc"]["cameraCopy"] = mCameraShift == "copy" ? 1u : 0u;
    dispatchOverOutput(ctx, data, vars);
    mStats.record(*ctx.cmd, ctx.globalFrame);
}

void GhostReSTIRInitial::executeBaseline(graph::RenderContext& ctx, const graph::RenderData& data) {
    SceneGpu& sceneGpu = beginFrame(ctx);
    gpu::ShaderVars vars = baselineVars(ctx, sceneGpu, "BaselineInitial.comp", mPyramidLevels.value_or(4));
    vars["Reservoirs"] = data.buffer(kReservoirs);
    vars["PathScratch"] = data.buffer(kPathScratch);
    vars["pc"]["indirectLevel"] = indirectLevel();
    vars["pc"]["rouletteFrom"] = mRouletteFrom.value_or(3);
    vars["pc"]["candidates"] = mCandidates.value_or(4);
    vars["pc"]["starLevel"] = mStarLevel.value_or(1);
    vars["pc"]["neeLevel"] = mNeeLevel.value_or(2);
    vars["pc"]["neeStep"] = mNeeStep.value_or(1.5f);
    vars["pc"]["tildeLevel"] = mBaseline.level();
    vars["pc"]["tildeStep"] = mBaseline.step();
    dispatchOverOutput(ctx, data, vars);
    mStats.record(*ctx.cmd, ctx.globalFrame);
}

std::map<std::string, double> GhostReSTIRInitial::metrics() {
    const auto& v = counters(true);
    if (mBaseline.baseline()) {
        std::map<std::string, double> m = {{"pixels", double(v[0])},
                                           {"candidates", double(v[1])},
                                           {"discardedCandidates", double(v[2])},
                                           {"retargetLost", double(v[3])},
                                           {"truncatedWalks", double(v[4])},
                                           {"maxBounces", double(mBaseline.bounces())},
                                           {"reservoirBytesPerPixel", double(mBaseline.reservoirBytes())}};
        addCutMetrics(m, "Pixels", &v[5]);
        if (mPyramid)
            for (const auto& [k, x] : mPyramid->metrics()) m[k] = x;
        return m;
    }
    const double paths = v[0];
    std::map<std::string, double> m = {{"paths", paths},
                                       {"discardedCandidates", double(v[1])},
                                       {"majorantViolations", double(v[2])},
                                       {"collisionsPerPath", paths > 0 ? restir::counter64(&v[3]) / paths : 0.0}};
    addCutMetrics(m, "Paths", &v[5]);
    static const char* kBins[] = {"samplesK0", "samplesK2", "samplesK3", "samplesK4Plus",
                                  "samplesCameraReplay", "samplesCameraToVolume", "samplesCameraThrough",
                                  "samplesK0BeforeX2",   "samplesCachedSuffix"};
    for (uint32_t i = 0; i < 9; ++i) m[kBins[i]] = double(v[kSampleStats + i]);
    return m;
}

bool GhostReSTIRInitial::renderUI(Ui& ui) {
    const bool changed = RenderPass::renderUI(ui);
    const auto& v = counters(false);
    if (mBaseline.baseline())
        ui.text("pixels " + std::to_string(v[0]) + ", truncated walks " + std::to_string(v[4]));
    else
        ui.text("paths " + std::to_string(v[0]) + ", discarded candidates " + std::to_string(v[1]));
    return changed;
}

}  // namespace ghost::passes
