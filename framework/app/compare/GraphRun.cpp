#include "GraphRun.h"

#include <chrono>
#include <cstdio>

#include "app/common/RenderSetup.h"
#include "core/Error.h"
#include "core/Profiler.h"
#include "graph/GraphRunner.h"

namespace ghost::compare {

std::string measuredOutput(graph::ExecutionPlan& plan, const graph::RenderGraph& graph) {
    for (const auto& out : plan.outputs())
        if (!app::isDisplayOutput(plan, out)) return out;
    fail(graph.label(), ": no marked output is linear radiance (float); ghost-compare measures one");
}

GraphRunResult runGraph(const gpu::DevicePtr& device, Scene& scene, graph::RenderGraph& graph, Resolution res,
                        const GraphRunRequest& request) {
    Profiler profiler;
    graph::GraphRunner runner(device, graph, &profiler);
    runner.setResolution(res.width, res.height);
    runner.setScene(&scene);
    runner.setSeed(request.seed);
    GraphRunResult result;
    result.output = measuredOutput(runner.compile(), graph);

    app::SceneAnimator animator;
    const size_t n = request.times.size();
    std::vector<double> wall;
    for (size_t f = 0; f < n; ++f) {
        auto t0 = std::chrono::steady_clock::now();
        animator.advance(scene, runner, request.times[f], uint32_t(f));
        runner.renderFrame();
        // Reading back waits for the frame, so frames do not overlap and each wall time is the frame's own.
        if (request.readEveryFrame || f + 1 == n)
            result.images.push_back(runner.readOutput(result.output));
        else
            runner.finish();
        wall.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        std::fprintf(stderr, "  %s: frame %zu/%zu (t = %.3f s) %.0f ms\n", request.label.c_str(), f + 1, n,
                     request.times[f], wall.back());
    }
    runner.finish();
    result.metrics = app::planMetrics(*runner.plan());
    result.warnings = app::truncationWarnings(result.metrics);
    for (const std::string& w : result.warnings)
        std::fprintf(stderr, "  %s: warning: %s\n", request.label.c_str(), w.c_str());

    const auto passTimes = app::passGpuTimes(profiler, *runner.plan());
    result.timings.resize(n);
    for (size_t f = 0; f < n; ++f) {
        result.timings[f].wallMs = wall[f];
        for (const auto& [pass, records] : passTimes) {
            const double ms = f < records.size() ? records[f] : 0.0;
            result.timings[f].passMs[pass] = ms;
            result.timings[f].gpuMs += ms;
        }
    }
    return result;
}

namespace {
template <typename F>
double medianOver(const std::vector<FrameTiming>& timings, F value) {
    std::vector<double> v;
    const size_t first = timings.size() > 2 ? 1 : 0;
    for (size_t i = first; i < timings.size(); ++i) v.push_back(value(timings[i]));
    return computeStats(v).median;
}
}  // namespace

double medianGpuMs(const std::vector<FrameTiming>& timings) {
    return medianOver(timings, [](const FrameTiming& t) { return t.gpuMs; });
}

double medianPassMs(const std::vector<FrameTiming>& timings, const std::string& pass) {
    return medianOver(timings, [&](const FrameTiming& t) {
        auto it = t.passMs.find(pass);
        return it == t.passMs.end() ? 0.0 : it->second;
    });
}

}  // namespace ghost::compare
