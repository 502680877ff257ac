#include "GhostInitial.h"

#include "scene/Scene.h"
#include "scene/SceneGpu.h"

namespace ghost::passes::restir {

namespace {
const char* kInitialState = "initialState";
}

GhostInitial::GhostInitial(GhostPass& node, PropertyList& list, const PathSettings& path)
    : GhostStage(node, "Initial.comp", true), mPath(path) {
    list.add("shift", mShift, {"hybrid", "replay", "reconnection"},
             "shift mapping of the samples: replay the prefix and reconnect at the first rough pair past x_1"
             " (hybrid), replay whole paths (replay), or reconnect at x_2 whatever the roughness"
             " (reconnection); stored with each sample, so every reuse pass shifts it the same way");
    list.add("cameraShift", mCameraShift, {"replay", "copy"},
             "method ghost: how a shift traces the camera segment: replay delta tracking from the offset's camera ray, or keep"
             " its end (copy: x_1 at the same distance along the offset's ray through forced nulls, or no real"
             " collision; shaders/restir/GhostReservoir.glsl)");
    list.add("nearField", mNearField,
             "reconnect only across more than this distance (world units; unset: 1% of the scene's diagonal)")
        .range(0.0f, 1e6f);
    list.add("maxAnisotropy", mMaxAbsG, "a medium vertex is rough when |g| is at most this").range(0.0f, 1.0f);
    list.add("minRoughness", mMinRough, "a glossy surface vertex is rough from this roughness on (diffuse: always)")
        .range(0.0f, 1.0f);
    list.add("paths", mPaths,
             "method ghost: candidate paths per pixel, one dispatch each; every event of every path is a candidate "
             "(w = luminance(F) / paths), the reservoir's confidence M is the path count and its expected estimate "
             "their mean (1: one path, as the paper)")
        .range(1, 16);
    list.add("emission", mEmission, {"segment", "collision"},
             "method ghost: the candidates of a medium's emission: one event per segment of the path, the sum over "
             "its tentative collisions (segment), or one per tentative collision (collision, as before "
             "2026-12-25); the pixel's estimate is the same sum, but a candidate that is one collision's emission "
             "has that point's colour and is found by a replay only where the offset segment has a tentative "
             "collision of the same index; stored with the sample, and every kernel that replays the samples is "
             "built for it (README, Reuse ablation)");
    list.add("lookup", mLookup, {"trilinear", "stochastic", "auto"},
             "method ghost: density at tentative collisions: trilinear, or stochastic (one of the 8 voxels drawn "
             "with its trilinear weight, as the PathTracer's lookup: an unbiased estimate at an eighth of the "
             "reads), each walk of the path (a flight, a shadow ray) drawing from a stream of its own so that "
             "every shift of the sample replays the same draws; auto: stochastic unless the scene's medium emits "
             "(there each emission event's target holds the drawn densities: with one event per segment too, "
             "stochastic lookups take 12-17% off the explosion's frame but raise its MAPE by 8% and its relMSE 3x "
             "at 128x72); stored with "
             "the sample, and every kernel that replays the samples is built for it when the graph compiles "
             "(shaders/volume/Volume.glsl; README, What a shift costs)");
}

void GhostInitial::reflect(graph::RenderPassReflection& r) const {
    // paths > 1: per pixel between the dispatches, the sum of the candidates' F / paths and their weights' sum.
    r.addInternal(kInitialState, "method ghost, paths > 1: per pixel between dispatches, the candidates' sums")
        .buffer(16, mPaths > 1 ? 0 : 1);
}

uint32_t GhostInitial::begin(SceneGpu&) { return mPaths; }

void GhostInitial::compile(const graph::CompileData& cd) {
    ReplaySettings settings;  // cameraCopy stays false: Initial records the camera segment but never shifts one
    settings.stochasticLookup = resolveLookup();
    settings.collisionEmission = mEmission == "collision";
    if (cd.published) {
        (*cd.published)[kPublishedLookup] = settings.stochasticLookup ? "stochastic" : "trilinear";
        (*cd.published)[kPublishedCameraShift] = mCameraShift;
        (*cd.published)[kPublishedEmission] = mEmission;
    }
    useReplay(settings);
}

bool GhostInitial::resolveLookup() const {
    if (mLookup != "auto") return mLookup == "stochastic";
    const Scene* scene = mNode.scene();
    if (!scene || scene->volumes().empty()) return false;  // nothing to look up
    for (const Volume& v : scene->volumes())
        if ((v.gpuParams().flags & (kVolumeHasEmission | kVolumeHasTemperature)) != 0) return false;
    return true;
}

uint32_t GhostInitial::shiftMode() const {
    // shaders/restir/GhostReservoir.glsl kShiftHybrid, kShiftReplay, kShiftReconnection
    return mShift == "replay" ? 1u : mShift == "reconnection" ? 2u : 0u;
}

float GhostInitial::nearField() const {
    if (mNearField) return *mNearField;
    const Scene* scene = mNode.scene();
    if (!scene) return 0.0f;
    const Bounds3f b = scene->bounds();
    return b.empty() ? 0.0f : 0.01f * length(b.diagonal());
}

gpu::ShaderVars GhostInitial::vars(graph::RenderContext& ctx, const graph::RenderData& data, SceneGpu& scene,
                                   uint32_t index) {
    gpu::ShaderVars vars(mKernel);
    scene.bind(vars);
    vars["State"] = data.buffer(kInitialState);
    vars["pc"]["pathIndex"] = index;
    vars["pc"]["paths"] = mPaths;
    mPath.setPushConstants(vars, ctx, mNode.scene());
    vars["pc"]["shift"] = shiftMode();
    vars["pc"]["nearField"] = nearField();
    vars["pc"]["maxAbsG"] = mMaxAbsG;
    vars["pc"]["minRough"] = mMinRough;
    vars["pc"]["cameraCopy"] = mCameraShift == "copy" ? 1u : 0u;
    return vars;
}

std::map<std::string, double> GhostInitial::metrics() {
    const auto& v = mNode.counters(true);
    const double paths = v[0];
    std::map<std::string, double> m = {{"paths", paths},
                                       {"discardedCandidates", double(v[1])},
                                       {"majorantViolations", double(v[2])},
                                       {"collisionsPerPath", paths > 0 ? counter64(&v[3]) / paths : 0.0}};
    addCutMetrics(m, "Paths", &v[5]);
    static const char* kBins[] = {"samplesK0", "samplesK2", "samplesK3", "samplesK4Plus",
                                  "samplesCameraReplay", "samplesCameraToVolume", "samplesCameraThrough",
                                  "samplesK0BeforeX2",   "samplesCachedSuffix"};
    for (uint32_t i = 0; i < 9; ++i) m[kBins[i]] = double(v[kInitialSampleStats + i]);
    m["stochasticLookup"] = mReplay.stochasticLookup ? 1.0 : 0.0;  // what `lookup` (auto included) gave this plan
    return m;
}

std::string GhostInitial::status() const {
    const auto& v = mNode.counters(false);
    return "paths " + std::to_string(v[0]) + ", discarded candidates " + std::to_string(v[1]);
}

}  // namespace ghost::passes::restir
