// PathTracerScenes: what the path tracer tests share: procedural VDB grids and scene files written into a
// temporary folder, scenes loaded and uploaded, PathTracer renders collected frame by frame, the CPU reference
// integral of transmittance and emission along a ray (midpoint rule over the scene's own CPU grids), and the
// sample statistics the assertions use.
#pragma once

#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/Image.h"
#include "core/Properties.h"
#include "graph/RenderGraph.h"
#include "scene/Scene.h"

namespace ghost::test {

// Writes an OpenVDB file with one float grid per name, N^3 voxels at index [0, N) (voxel size 1), values
// from fn(name, i, j, k); zero values stay inactive.
using GridFn = std::function<float(const std::string& grid, int i, int j, int k)>;
std::filesystem::path writeVdb(const std::string& file, const std::vector<std::string>& grids, int n, const GridFn& fn);

// The folder the test assets go to (made once per process).
std::filesystem::path testFolder();

// A scene file in the test folder from JSON text.
std::filesystem::path writeScene(const std::string& file, const std::string& json);

// Loads a scene at the given resolution and uploads it (SceneGpu::attach).
std::unique_ptr<Scene> loadGpuScene(const std::filesystem::path& file, uint32_t width, uint32_t height);

// Renders `frames` frames of a one-pass graph (PathTracer with `props`) and returns every frame's color.
struct RenderResult {
    std::vector<Image> frames;
    double discardedPaths = 0, majorantViolations = 0;
    double truncatedPaths = 0;  // paths a safety limit or the driver's loop limit cut short (shaders/limits.glsl)
    std::map<std::string, double> metrics;  // every metric after the last frame, as "PT.<metric>"
};
// `time`: the scene time of every frame (an animated scene held still).
RenderResult renderPathTracer(Scene& scene, const Properties& props, uint32_t frames, uint32_t seed = 1, double time = 0.0);

// Renders `frames` frames of any graph and returns every frame of `output`, every marked output after the last
// frame, and the metrics of every pass after the last frame, as "<Pass>.<metric>". Frame f is rendered at scene
// time timeOf(f) (no function: time 0, a static scene), so camera keyframes and volume sequences play.
struct GraphRender {
    std::vector<Image> frames;
    std::map<std::string, Image> lastOutputs;
    std::map<std::string, double> metrics;
};
using FrameTime = std::function<double(uint32_t frame)>;
GraphRender renderGraph(Scene& scene, graph::RenderGraph& g, const std::string& output, uint32_t frames, uint32_t seed = 1,
                        const FrameTime& timeOf = {});

// Calls fn for every shipped scene (scenes/*.json) the path sampler takes (one volume or none), loaded at
// width x height, with a SCOPED_TRACE naming it.
void forEachShippedScene(uint32_t width, uint32_t height, const std::function<void(Scene&)>& fn);
// Every value of every frame is finite, and not all of them are zero.
void expectFiniteAndLit(const std::vector<Image>& frames);
// Every pass metric that counts trouble ("<Pass>.truncated*", ".cut*", "discarded*", "*Mismatches", "nonFinite*",
// "majorantViolations": paths cut short, non-finite samples dropped, stored targets that differ) is zero.
void expectNoTrouble(const std::map<std::string, double>& metrics);

// Transmittance and emitted radiance along a ray through volume 0 (midpoint rule, `steps` steps), with the
// trilinear density delta tracking sees, or (`nearest`) the nearest-voxel one regular tracking sees.
struct RayIntegral {
    double T = 1;
    double emission[3] = {0, 0, 0};
};
RayIntegral integrateRay(const Scene& scene, const Ray& ray, int steps = 1024, bool nearest = false);

// The expected value of a per-ray quantity over a pixel's footprint (k x k sub-pixel grid of camera rays).
double pixelFootprintMean(const Scene& scene, uint32_t x, uint32_t y, int k, const std::function<double(const Ray&)>& f);

// Mean and standard error of a set of samples.
struct SampleStats {
    double mean = 0, stdError = 0;
    size_t n = 0;
};
SampleStats sampleStats(const std::vector<double>& v);

}  // namespace ghost::test
