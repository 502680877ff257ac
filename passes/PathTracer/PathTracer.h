// PathTracer: the Null-Scattering reference (docs/algorithms.md section 2): pbrt-v4-style volumetric path tracing
// with grey extinction. Delta tracking over the majorant grid (one exponential optical depth per tentative
// collision, per-segment random streams), emission at every tentative collision, next-event estimation with
// ratio-tracked shadow rays and the null-scattering MIS (r_u, r_l) against phase / BSDF sampling,
// Henyey-Greenstein media, diffuse + GGX metallic/roughness surfaces, quad lights, emissive triangles, point and
// spot lights and the environment; Russian roulette after the second bounce. A regular-tracking mode (voxel DDA,
// shaders/volume/RegularTracking.glsl) is there for comparison. Primary rays come from the scene's
// camera with a random sub-pixel position per path. The path itself is the shared sampler
// shaders/path/NullScatteringPath.glsl (the ReSTIR passes draw and replay the same paths); the kernel sums its
// events. Scenes with more than one volume are refused (the tracking of overlapping media is not written yet).
// pathsPerThread > 1 regenerates paths: one loop over segments starts a thread's next path as soon as one ends
// (ceil(spp / pathsPerThread) dispatches a frame; 0: pathsPerThread(), bounded by lavapipe's loop limiter). The
// stochastic lookup draws one of the 8 voxels around a tentative collision with its trilinear weight from a stream
// of its own: an unbiased estimate of the trilinear density in [0, mu_bar], all delta and ratio tracking need (the
// blackbody is not linear in temperature, so emission stays trilinear). The sobol sampler gives a path's first
// draws of each stream as Owen-scrambled Sobol points shuffled per pixel (independent: pcg4d hashes).
//
// Inputs:     none (needs a scene on the GPU: ghost-render --scene FILE)
// Outputs:    color    rgba32f, output resolution: this frame's mean radiance over `spp` paths per pixel
// Properties: declared in PathTracer.cpp; README "Pass reference" (ghost-render --list-passes --properties).
// Random streams: hash(pixel, frame, path, segment, RenderContext::seed) with the plan's frame index.
// Metrics: discardedPaths (non-finite, dropped), majorantViolations (sigma_t > mu_bar seen), paths,
//          collisionsPerPath, truncatedPaths and per reason cutMajorantWalk, cutTentativeCollisions,
//          cutPathSegments, cutRegularSteps, cutByDriverLoopLimit (shaders/limits.glsl), all since the last compile;
//          laneOccupancy where the device compiles with GHOST_LANE_STATS (Stats::laneWork).
#pragma once

#include "PathSettings.h"
#include "gpu/GpuReadback.h"
#include "graph/RenderPass.h"

namespace ghost::passes {

class PathTracer : public graph::RenderPass {
public:
    PathTracer(gpu::DevicePtr device, const Properties& props);
    std::string type() const override { return "PathTracer"; }
    graph::RenderPassReflection reflect(const graph::CompileData& data) const override;
    void compile(const graph::CompileData& data) override;
    void execute(graph::RenderContext& ctx, const graph::RenderData& data) override;
    void setScene(Scene* scene) override { mScene = scene; }
    bool renderUI(Ui& ui) override;
    std::map<std::string, double> metrics() override;

    // Counters since the last compile (waits for the frame that wrote them).
    struct Stats {
        uint64_t discardedPaths = 0, majorantViolations = 0, paths = 0, collisions = 0;
        // Paths cut short, per reason of shaders/limits.glsl (a path may count under several).
        uint64_t cutPaths[5] = {};  // kCutReasons (passes/WalkCuts.h)
        // With the device define GHOST_LANE_STATS (benchmarks: ghost-bench-pathtracer --lanes), else 0: the sum over
        // paths of their work (tentative collisions + 1) and the sum over subgroups of the subgroup's size times
        // its busiest lane's work; their ratio is the SIMD lane occupancy of the tracking loops.
        uint64_t laneWork = 0, groupWork = 0;
        uint64_t truncatedPaths() const {
            uint64_t n = 0;
            for (uint64_t c : cutPaths) n += c;
            return n;
        }
    };
    Stats stats() const;
    uint32_t maxBounces() const;
    // The paths per thread of the next dispatch: the property, or when it is 0 (automatic) 8, on lavapipe the
    // most that keeps about 64 tentative collisions per thread and dispatch (from the newest counters; 1 before
    // any and after a cut by the loop limiter), at most 8.
    uint32_t pathsPerThread() const;

private:
    uint32_t mSpp = 1;
    uint32_t mPathsPerThread = 0;  // 0: automatic (pathsPerThread())
    PathSettings mPath;  // maxBounces, mis
    std::string mTracking = "delta";
    std::string mLookup = "stochastic";
    std::string mSampler = "sobol";
    Scene* mScene = nullptr;
    bool mResetStats = true;
    gpu::ComputePipelinePtr mKernel;
    gpu::GpuReadback<uint32_t> mStats;  // PathTracer.comp's counters
    static Stats statsOf(const std::vector<uint32_t>& words);
    void buildKernel();
};

}  // namespace ghost::passes
