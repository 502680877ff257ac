// GraphRun: renders one prepared graph on a scene over a list of frame times and returns each frame's linear
// output (the graph's first marked float output), its per-pass GPU times and its wall time. The reference and
// every compared method render through it; progress lines go to stderr.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/Cli.h"
#include "core/Image.h"
#include "gpu/Gpu.h"
#include "graph/ExecutionPlan.h"
#include "graph/RenderGraph.h"
#include "scene/Scene.h"

namespace ghost::compare {

struct FrameTiming {
    double gpuMs = 0;                      // the sum of every pass's GPU time in this frame
    std::map<std::string, double> passMs;  // by pass name
    double wallMs = 0;                     // recording, submitting, waiting for the GPU and reading back
};

struct GraphRunRequest {
    std::vector<double> times;  // one frame per entry: the scene time it renders
    uint32_t seed = 0;
    bool readEveryFrame = true;  // false: only the last frame's image is read back (a reference)
    std::string label;           // "scene/method", for progress lines
};

struct GraphRunResult {
    std::string output;         // the measured output, "Pass.field"
    std::vector<Image> images;  // per frame (or only the last)
    std::vector<FrameTiming> timings;
    std::map<std::string, double> metrics;  // the passes' metrics after the last frame ("Pass.metric")
    std::vector<std::string> warnings;      // app::truncationWarnings of those metrics (printed by runGraph)
};

GraphRunResult runGraph(const gpu::DevicePtr& device, Scene& scene, graph::RenderGraph& graph, Resolution res,
                        const GraphRunRequest& request);
// The first marked output with a linear (float) format; fails naming the graph when there is none.
std::string measuredOutput(graph::ExecutionPlan& plan, const graph::RenderGraph& graph);
// Median of a run's frame GPU times, leaving out the first frame (the first dispatch compiles kernels on some
// drivers) when there are more than two.
double medianGpuMs(const std::vector<FrameTiming>& timings);
double medianPassMs(const std::vector<FrameTiming>& timings, const std::string& pass);

}  // namespace ghost::compare
