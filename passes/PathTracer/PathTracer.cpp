// PathTracer: properties, the scene checks and the dispatch of PathTracer.comp (see PathTracer.h).
#include "PathTracer.h"

#include <algorithm>
#include <cstring>

#include "scene/Scene.h"
#include "scene/SceneGpu.h"

namespace ghost::passes {

namespace {
const char* kColor = "color";
const char* kSpp = "spp";
const char* kMaxBounces = "maxBounces";
const char* kMis = "mis";
const char* kTracking = "tracking";
const std::vector<std::string> kMisModes = {"nee", "phase", "mis"};  // order = kMisNee, kMisPhase, kMisBoth
const std::vector<std::string> kTrackings = {"delta", "regular"};
// Stats words (PathTracer.comp): discarded, violations, paths, collisions (2 words), then one per cut reason.
constexpr uint32_t kCutReasons = 5;
constexpr uint32_t kStatsCount = 5 + kCutReasons;
// Metric names of the cut reasons, in the order of shaders/limits.glsl's bits.
const char* kCutNames[kCutReasons] = {"cutMajorantWalk", "cutTentativeCollisions", "cutPathSegments", "cutRegularSteps",
                                      "cutByDriverLoopLimit"};
constexpr uint32_t kMaxSpp = 4096, kMaxBouncesLimit = 1024;

uint32_t indexOf(const std::vector<std::string>& v, const std::string& s) {
    return uint32_t(std::find(v.begin(), v.end(), s) - v.begin());
}
}  // namespace

PathTracer::PathTracer(gpu::DevicePtr device, const Properties& props) : RenderPass(std::move(device)) {
    mSpp = props.get<uint32_t>(kSpp, mSpp);
    if (props.has(kMaxBounces)) mMaxBounces = props.get<uint32_t>(kMaxBounces, 8);
    mMis = props.get<std::string>(kMis, mMis);
    mTracking = props.get<std::string>(kTracking, mTracking);
    if (mSpp < 1 || mSpp > kMaxSpp) fail("property '", kSpp, "': expected 1 to ", kMaxSpp, ", got ", mSpp);
    if (mMaxBounces && *mMaxBounces > kMaxBouncesLimit)
        fail("property '", kMaxBounces, "': expected 0 to ", kMaxBouncesLimit, ", got ", *mMaxBounces);
    if (indexOf(kMisModes, mMis) == kMisModes.size())
        fail("property '", kMis, "': expected nee, phase or mis, got \"", mMis, "\"");
    if (indexOf(kTrackings, mTracking) == kTrackings.size())
        fail("property '", kTracking, "': expected delta or regular, got \"", mTracking, "\"");
    mKernel = createKernel("PathTracer.comp");
    mStats = mDevice->createBuffer({kStatsCount * 4, gpu::MemoryType::DeviceLocal, "PathTracer.stats"});
    mStatsReadback = mDevice->createBuffer({kStatsCount * 4, gpu::MemoryType::Readback, "PathTracer.stats.readback"});
    std::memset(mStatsReadback->mapped(), 0, kStatsCount * 4);
}

graph::RenderPassReflection PathTracer::reflect(const graph::CompileData&) const {
    graph::RenderPassReflection r;
    r.addOutput(kColor, "linear radiance, this frame's mean over spp paths").texture2D().format(gpu::Format::RGBA32Float);
    return r;
}

void PathTracer::compile(const graph::CompileData&) { mResetStats = true; }

uint32_t PathTracer::maxBounces() const {
    if (mMaxBounces) return *mMaxBounces;
    return mScene ? mScene->desc().render.maxBounces : 8;
}

void PathTracer::execute(graph::RenderContext& ctx, const graph::RenderData& data) {
    SceneGpu& sceneGpu = requireSceneGpu(mScene, name(), type());
    if (mScene->volumes().size() > 1)
        fail("pass '", name(), "' (PathTracer): scene '", mScene->desc().sourceFile.string(), "' has ",
             mScene->volumes().size(), " volumes; the path tracer tracks one medium (volume 0) so far");
    if (mResetStats) {
        ctx.cmd->fillBuffer(*mStats, 0);
        mResetStats = false;
    }
    // One path per pixel per dispatch (see PathTracer.comp: lavapipe's loop limit).
    for (uint32_t s = 0; s < mSpp; ++s) {
        gpu::ShaderVars vars(mKernel);
        sceneGpu.bind(vars);
        vars["gOutput"] = data.texture(kColor);
        vars["Stats"] = mStats;
        vars["pc"]["frame"] = uint32_t(ctx.frame);
        vars["pc"]["seed"] = ctx.seed;
        vars["pc"]["spp"] = mSpp;
        vars["pc"]["sampleIndex"] = s;
        vars["pc"]["maxBounces"] = maxBounces();
        vars["pc"]["misMode"] = indexOf(kMisModes, mMis);
        vars["pc"]["regular"] = mTracking == "regular" ? 1u : 0u;
        dispatchOverOutput(ctx, data, vars);
    }
    ctx.cmd->copyBuffer(*mStats, *mStatsReadback, kStatsCount * 4);
    ctx.cmd->hostReadBarrier(*mStatsReadback);
    mTracker = ctx.cmd->tracker();
    mReadbackSubmission = mTracker->submitted + 1;
}

PathTracer::Stats PathTracer::stats() const {
    if (mTracker) mTracker->wait(std::min(mReadbackSubmission, mTracker->submitted));
    uint32_t v[kStatsCount] = {};
    std::memcpy(v, mStatsReadback->mapped(), sizeof(v));
    Stats s{v[0], v[1], v[2], uint64_t(v[3]) | (uint64_t(v[4]) << 32), {}};
    for (uint32_t b = 0; b < kCutReasons; ++b) s.cutPaths[b] = v[5 + b];
    return s;
}

std::map<std::string, double> PathTracer::metrics() {
    Stats s = stats();
    std::map<std::string, double> m = {{"discardedPaths", double(s.discardedPaths)},
                                       {"majorantViolations", double(s.majorantViolations)},
                                       {"paths", double(s.paths)},
                                       {"collisionsPerPath", s.paths ? double(s.collisions) / double(s.paths) : 0.0},
                                       {"truncatedPaths", double(s.truncatedPaths())}};
    for (uint32_t b = 0; b < kCutReasons; ++b) m[kCutNames[b]] = double(s.cutPaths[b]);
    return m;
}

bool PathTracer::renderUI(Ui& ui) {
    int spp = int(mSpp);
    bool changed = false;
    if (ui.sliderInt(kSpp, spp, 1, 64)) mSpp = uint32_t(spp), changed = true;
    int bounces = int(maxBounces());
    if (ui.sliderInt(kMaxBounces, bounces, 0, 128)) mMaxBounces = uint32_t(bounces), changed = true;
    changed |= ui.combo(kMis, mMis, kMisModes);
    changed |= ui.combo(kTracking, mTracking, kTrackings);
    Stats s = stats();
    ui.text("paths " + std::to_string(s.paths) + ", discarded " + std::to_string(s.discardedPaths) +
            ", majorant violations " + std::to_string(s.majorantViolations) + ", truncated " +
            std::to_string(s.truncatedPaths()));
    return changed;
}

Properties PathTracer::properties() const {
    Properties p;
    p.set(kSpp, mSpp);
    if (mMaxBounces) p.set(kMaxBounces, *mMaxBounces);
    p.set(kMis, mMis);
    p.set(kTracking, mTracking);
    return p;
}

}  // namespace ghost::passes
