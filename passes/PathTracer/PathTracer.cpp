// PathTracer: properties, the scene checks and the dispatch of PathTracer.comp (see PathTracer.h).
#include "PathTracer.h"

#include <algorithm>

#include "WalkCuts.h"

#include "scene/Scene.h"
#include "scene/SceneGpu.h"

namespace ghost::passes {

namespace {
const char* kColor = "color";
const char* kSpp = "spp";
const char* kTracking = "tracking";
const std::vector<std::string> kTrackings = {"delta", "regular"};
const char* kLookup = "lookup";
const std::vector<std::string> kLookups = {"stochastic", "trilinear"};
const char* kSampler = "sampler";
const std::vector<std::string> kSamplers = {"independent", "sobol"};
// Stats words (PathTracer.comp): discarded, violations, paths, collisions (2 words), one per cut reason, then (only
// with the device define GHOST_LANE_STATS) lane work and group work (2 words each).
constexpr uint32_t kLaneWords = 5 + kCutReasons;
constexpr uint32_t kStatsCount = kLaneWords + 4;
constexpr uint32_t kMaxSpp = 4096;
const char* kPathsPerThread = "pathsPerThread";
constexpr uint32_t kMaxPathsPerThread = 256;
// pathsPerThread 0 (automatic): at most kAutoPathsPerThread; on a device with lavapipe's loop limiter, about
// kAutoCollisionBudget tentative collisions per thread and dispatch (at 10-50 loop iterations each, well inside the
// limiter's 65535 for the longest paths too: the Disney cloud at 20.6 collisions per path was cut at 8 paths per
// thread, 5 of 131072 paths, and not at 4).
constexpr uint32_t kAutoPathsPerThread = 8;
constexpr double kAutoCollisionBudget = 64.0;
}  // namespace

PathTracer::PathTracer(gpu::DevicePtr device, const Properties& props)
    : RenderPass(std::move(device)), mStats(mDevice, kStatsCount, "PathTracer.stats") {
    mProperties.add(kSpp, mSpp, "paths per pixel per frame").range(1, kMaxSpp).slider(1, 64);
    mProperties
        .add(kPathsPerThread, mPathsPerThread,
             "paths one thread traces per dispatch, each started as the last ends (fewer idle SIMD lanes); 0: "
             "automatic (on lavapipe from the collisions per path, within its loop limit); images do not depend "
             "on it")
        .range(0, kMaxPathsPerThread)
        .slider(0, 32);
    mPath.declare(mProperties, &mScene);
    mProperties.add(kTracking, mTracking, kTrackings,
                    "delta: delta tracking, ratio-tracked shadow rays (null scattering); regular: the Baseline's "
                    "voxel DDA over the nearest-lookup density (exact optical depths, cost grows with resolution)");
    mProperties.add(kLookup, mLookup, kLookups,
                    "density at tentative collisions: stochastic: one voxel drawn with the trilinear weights "
                    "(unbiased, 1 fetch); trilinear: the weighted 8 voxels (8 fetches); emission and temperature stay "
                    "trilinear");
    mProperties.add(kSampler, mSampler, kSamplers,
                    "random draws: independent: hashed streams; sobol: a pixel's samples stratified (Owen-scrambled "
                    "Sobol, shaders/qmc.glsl), lower noise at the same spp; the sample index is frame * spp + path");
    mProperties.read(props);
}

// The kernel for the scene's kind (sceneKernelDefines), the lookup (GHOST_STOCHASTIC_LOOKUP: shaders/volume/Volume.glsl)
// and the sampler, built when the plan is compiled (with the graph's other kernels); an edit of the property or a
// new scene recompiles the graph (RenderGraph::touch, GraphRunner::setScene).
void PathTracer::buildKernel() {
    std::vector<gpu::ShaderDefine> defines = sceneKernelDefines(mScene);
    if (mLookup == "stochastic") defines.push_back({"GHOST_STOCHASTIC_LOOKUP", ""});
    if (mSampler == "sobol") defines.push_back({"GHOST_QMC_SAMPLER", ""});
    mKernel = kernelFor("PathTracer.comp", std::move(defines));
}

graph::RenderPassReflection PathTracer::reflect(const graph::CompileData&) const {
    graph::RenderPassReflection r;
    r.addOutput(kColor, "linear radiance, this frame's mean over spp paths").texture2D().format(gpu::Format::RGBA32Float);
    return r;
}

void PathTracer::compile(const graph::CompileData&) {
    mResetStats = true;
    buildKernel();
}

uint32_t PathTracer::maxBounces() const { return mPath.maxBounces.of(mScene); }

uint32_t PathTracer::pathsPerThread() const {
    if (mPathsPerThread > 0) return mPathsPerThread;
    if (!mDevice->info().loopLimiter) return kAutoPathsPerThread;
    // lavapipe: from the newest counters (never waits); 1 until there are any, and after any cut by the limiter.
    const Stats s = statsOf(mStats.latest().values);
    if (s.paths == 0 || s.cutPaths[kCutByDriverLoopLimit] > 0) return 1;
    const double collisionsPerPath = double(s.collisions) / double(s.paths);
    return std::clamp(uint32_t(kAutoCollisionBudget / (collisionsPerPath + 2.0)), 1u, kAutoPathsPerThread);
}

void PathTracer::execute(graph::RenderContext& ctx, const graph::RenderData& data) {
    SceneGpu& sceneGpu = requireSceneGpu(mScene, name(), type());
    if (mScene->volumes().size() > 1)
        fail("pass '", name(), "' (PathTracer): scene '", mScene->desc().sourceFile.string(), "' has ",
             mScene->volumes().size(), " volumes; the path tracer tracks one medium (volume 0) so far");
    if (mResetStats) {
        ctx.cmd->fillBuffer(*mStats.buffer(), 0);
        mResetStats = false;
    }
    // pathsPerThread paths per pixel per dispatch (see PathTracer.comp: path regeneration and lavapipe's loop limit).
    const uint32_t perThread = pathsPerThread();
    for (uint32_t s = 0; s < mSpp; s += perThread) {
        gpu::ShaderVars vars(mKernel);
        sceneGpu.bind(vars);
        vars["gOutput"] = data.texture(kColor);
        vars["Stats"] = mStats.buffer();
        mPath.setPushConstants(vars, ctx, mScene);
        vars["pc"]["spp"] = mSpp;
        vars["pc"]["sampleIndex"] = s;
        vars["pc"]["paths"] = std::min(perThread, mSpp - s);
        vars["pc"]["regular"] = mTracking == "regular" ? 1u : 0u;
        dispatchOverOutput(ctx, data, vars);
    }
    mStats.record(*ctx.cmd, ctx.globalFrame);
}

PathTracer::Stats PathTracer::statsOf(const std::vector<uint32_t>& v) {
    Stats s{v[0], v[1], v[2], uint64_t(v[3]) | (uint64_t(v[4]) << 32), {}};
    for (uint32_t b = 0; b < kCutReasons; ++b) s.cutPaths[b] = v[5 + b];
    s.laneWork = uint64_t(v[kLaneWords]) | (uint64_t(v[kLaneWords + 1]) << 32);
    s.groupWork = uint64_t(v[kLaneWords + 2]) | (uint64_t(v[kLaneWords + 3]) << 32);
    return s;
}

PathTracer::Stats PathTracer::stats() const { return statsOf(mStats.read().values); }

std::map<std::string, double> PathTracer::metrics() {
    Stats s = stats();
    std::map<std::string, double> m = {{"discardedPaths", double(s.discardedPaths)},
                                       {"majorantViolations", double(s.majorantViolations)},
                                       {"paths", double(s.paths)},
                                       {"collisionsPerPath", s.paths ? double(s.collisions) / double(s.paths) : 0.0}};
    addCutMetrics(m, "Paths", &mStats.read().values[5]);
    if (s.groupWork > 0) m["laneOccupancy"] = double(s.laneWork) / double(s.groupWork);
    m["pathsPerThread"] = double(pathsPerThread());  // what the next dispatch uses
    return m;
}

bool PathTracer::renderUI(Ui& ui) {
    const bool changed = RenderPass::renderUI(ui);
    // The newest counters the GPU has finished: never waits for a frame.
    Stats s = statsOf(mStats.latest().values);
    ui.text("paths " + std::to_string(s.paths) + ", discarded " + std::to_string(s.discardedPaths) +
            ", majorant violations " + std::to_string(s.majorantViolations) + ", truncated " +
            std::to_string(s.truncatedPaths()));
    return changed;
}

}  // namespace ghost::passes
