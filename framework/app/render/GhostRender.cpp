// ghost-render: renders a graph file headless and writes every marked output as DIR/<Pass>.<field>.exr, a PNG
// preview of the display output (the first marked output), and optionally a profile capture and a trace.
#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>

#include <nlohmann/json.hpp>

#include "GitCommit.h"

#include "PassLibrary.h"
#include "app/common/PartialRender.h"
#include "app/common/RenderSetup.h"
#include "core/Hash.h"
#include "graph/GraphFile.h"
#include "core/Cli.h"
#include "core/Error.h"
#include "core/File.h"
#include "core/Image.h"
#include "core/Log.h"
#include "core/Profiler.h"
#include "graph/GraphRunner.h"
#include "graph/PassReference.h"
#include "scene/Scene.h"

using namespace ghost;
namespace fs = std::filesystem;

namespace {

struct Options {
    std::string graphFile, sceneFile, outDir = "out", profileFile, traceFile, deviceName, sampleRange, format;
    std::vector<std::string> sets;  // --set PASS.PROPERTY=VALUE
    uint32_t frames = 1, spp = 0, seed = 0, warmup = 0;
    float fps = 24.f;
    float time = -1.f;  // --time: one fixed instant for every frame
    Resolution res{256, 256};
    bool validation = false, listPasses = false, listProperties = false, dumpPlan = false, warmupGiven = false,
         resGiven = false, timeGiven = false, framesGiven = false;
};

int finishRun(const Options& o, graph::GraphRunner& runner, Profiler& profiler, const graph::RenderGraph& graph,
              gpu::Device& device);

// The marked outputs a partial render writes: those an Accumulate pass produces (a sum over the range's frames
// is their mean times the count). Refused before rendering: a graph with temporal history (its frames depend on
// the frames before the range) or with no accumulated output.
std::vector<std::string> partialRenderOutputs(graph::ExecutionPlan& plan, const graph::RenderGraph& graph) {
    if (!plan.historyEdges().empty())
        fail("option --sample-range: ", graph.label(), " carries history between frames (", plan.historyEdges().front().from,
             " -> ", plan.historyEdges().front().to, "), so frames A .. B-1 alone differ from those of a full render; "
             "expected a graph without history edges, such as graphs/reference.json");
    std::vector<std::string> out;
    for (const std::string& name : plan.outputs()) {
        const std::string pass = name.substr(0, name.find('.'));
        for (const auto& pp : plan.passes())
            if (pp.name == pass && pp.type == "Accumulate") out.push_back(name);
    }
    if (out.empty())
        fail("option --sample-range: ", graph.label(), " marks no output of an Accumulate pass; expected a graph that "
             "averages its frames, such as graphs/reference.json");
    return out;
}

// What partials of one run share (ghost-merge refuses to mix runs): the graph as configured (after --set and
// --spp), the scene file's name and text (not its path: hosts of one job keep the checkout in different places),
// seed, scene time and resolution.
nlohmann::json partialRunIdentity(const Options& o, const graph::RenderGraph& graph, Resolution res) {
    nlohmann::json id;
    id["graph"] = graph.name();
    id["graphHash"] = Hasher().add(graph::graphToText(graph)).hex();
    id["scene"] = o.sceneFile.empty() ? "" : fs::path(o.sceneFile).filename().string();  // hosts' paths differ
    id["sceneHash"] = o.sceneFile.empty() ? "" : Hasher().add(readTextFile(o.sceneFile)).hex();
    id["seed"] = o.seed;
    id["time"] = o.timeGiven ? double(o.time) : 0.0;
    id["resolution"] = {res.width, res.height};
    return id;
}

// The samplers index a pixel's samples as frame * spp + path in 32 bits (PathTracer.comp, qmc.glsl): past 2^32
// the sequence wraps and frames repeat earlier ones. Frames up to `endFrame` (exclusive) must stay below that.
void checkSampleIndexRange(graph::RenderGraph& graph, uint64_t endFrame, const std::string& what) {
    for (const auto& node : graph.passes()) {
        const Properties p = graph.currentProperties(node);
        if (!p.has("spp")) continue;
        const uint64_t spp = std::max<uint64_t>(1, p.get<uint32_t>("spp", 1u));
        const uint64_t limit = (uint64_t(1) << 32) / spp;  // frames whose samples the index addresses
        if (endFrame > limit)
            fail(what, ": frames up to ", endFrame, " at ", node.name, ".spp = ", spp,
                 " paths per frame need sample indices up to ", endFrame * spp, "; the sampler's 32-bit index (frame x "
                 "spp + path) addresses frames below ", limit, " (2^32 / ", spp, "), past which frames repeat earlier ones");
    }
}

void writePartials(graph::GraphRunner& runner, const std::map<std::string, double>& metrics,
                   const std::vector<std::string>& outputs, const app::SampleRange& range, nlohmann::json run,
                   const std::string& outDir) {
    for (const std::string& name : outputs) {
        const std::string frames = name.substr(0, name.find('.')) + ".frames";
        if (auto it = metrics.find(frames); it != metrics.end() && uint64_t(it->second) != range.count())
            fail("option --sample-range: ", name, " averaged ", it->second, " frames, not the range's ", range.count(),
                 " (an Accumulate pass in 'fixed' mode stops early; use 'infinite')");
        Image sum = runner.readOutput(name);
        for (float& v : sum.rgba) v *= float(range.count());
        run["output"] = name;
        const fs::path exr = fs::path(outDir) / (name + ".exr");
        writeExr(exr, sum, ExrPixelType::Float, app::partialAttributes(range, "sum", run.dump()));
        std::printf("wrote %s (the sum over frames %s; merge partials with ghost-merge)\n", exr.string().c_str(),
                    range.str().c_str());
    }
}

gpu::DevicePtr createDevice(const Options& o) {
    gpu::DeviceDesc desc;
    desc.nameFilter = o.deviceName;
    desc.validation = o.validation;
    return gpu::Device::create(desc);
}

// --list-passes: the pass types; with --properties each one's properties, read from a pass made on the device.
int listPasses(const Options& o) {
    if (!o.listProperties) {
        if (!o.format.empty()) fail("option --format goes with --properties (the reference of each pass's properties)");
        std::printf("pass types:\n");
        for (const auto& p : graph::PassRegistry::global().list())
            std::printf("  %-16s %s\n", p.type.c_str(), p.description.c_str());
        return 0;
    }
    const auto format = graph::parseReferenceFormat(o.format.empty() ? "text" : o.format, "--format");
    std::fputs(graph::passReference(graph::PassRegistry::global(), createDevice(o), format).c_str(), stdout);
    return 0;
}

int run(const Options& o) {
    if (o.listPasses) return listPasses(o);
    if (o.listProperties || !o.format.empty())
        fail("option ", o.listProperties ? "--properties" : "--format", " goes with --list-passes");
    if (o.graphFile.empty()) fail("--graph FILE is required (see --help)");
    // Checked before anything renders, not after the last frame.
    if (fs::exists(o.outDir) && !fs::is_directory(o.outDir))
        fail("option --out: '", o.outDir, "' is a file; expected a directory (or a path to create)");
    if (o.frames == 0) fail("option --frames: expected a positive integer, got 0");
    if (!(o.fps > 0.f)) fail("option --fps: expected a positive number, got ", o.fps);
    if (o.timeGiven && !(o.time >= 0.f)) fail("option --time: expected a non-negative number of seconds, got ", o.time);
    std::vector<PropertyOverride> overrides;
    for (const auto& s : o.sets) overrides.push_back(parsePropertyOverride(s));
    graph::RenderGraph graph = app::loadConfiguredGraph(o.graphFile, o.spp, overrides);
    // --sample-range A:B: frames A .. B-1 of the sequence, at one scene time, written as partial sums.
    std::optional<app::SampleRange> range;
    if (!o.sampleRange.empty()) {
        range = app::parseSampleRange(o.sampleRange, "option --sample-range");
        if (o.framesGiven) fail("option --sample-range sets the frames (", range->count(), "); drop --frames");
    }
    const uint32_t frames = range ? uint32_t(range->count()) : o.frames;
    checkSampleIndexRange(graph, range ? range->end : o.frames, range ? "option --sample-range: '" + o.sampleRange + "'"
                                                                       : "option --frames: " + std::to_string(o.frames));

    auto device = createDevice(o);

    // The scene: loaded (sequences wait for each frame, so renders are repeatable), uploaded, its resolution the
    // default. Loader errors name the file and the entry and end the program with exit code 1.
    std::unique_ptr<Scene> scene;
    Resolution res = o.res;
    if (!o.sceneFile.empty()) {
        scene = app::loadSceneOnDevice(device, o.sceneFile, o.resGiven ? &o.res : nullptr);
        if (!o.resGiven) res = app::sceneResolution(*scene);
    }

    Profiler profiler;
    profiler.setWarmupFrames(o.warmupGiven ? o.warmup : app::defaultWarmupFrames(o.frames));
    profiler.setTraceEnabled(!o.traceFile.empty());
    app::setRunMetadata(profiler, {&graph, o.graphFile, o.sceneFile, GHOST_GIT_COMMIT, res, o.seed}, *device);

    graph::GraphRunner runner(device, graph, &profiler);
    runner.setResolution(res.width, res.height);
    if (scene) runner.setScene(scene.get());
    runner.setSeed(o.seed);
    if (range) runner.setFrameOffset(range->begin);
    auto& plan = runner.compile();
    std::vector<std::string> partialOutputs;  // accumulated outputs, written as partial sums
    if (range) partialOutputs = partialRenderOutputs(plan, graph);
    if (o.dumpPlan) std::fputs(plan.describe().c_str(), stdout);
    std::fprintf(stderr, "rendering '%s' at %ux%u, %u frame%s%s, %zu passes\n", graph.name().c_str(), res.width,
                 res.height, frames, frames == 1 ? "" : "s",
                 range ? (" (frames " + range->str() + " of the sequence)").c_str() : "", plan.passes().size());

    const bool tty = ::isatty(STDERR_FILENO);
    auto start = std::chrono::steady_clock::now();
    app::SceneAnimator animator;
    for (uint32_t f = 0; f < frames; ++f) {
        auto t0 = std::chrono::steady_clock::now();
        if (scene) {
            // Accumulating passes average over every frame they see: an animated scene accumulates across its
            // motion unless --time fixes the instant, and temporal history follows the motion. Only a cut (a
            // sequence looping back) resets history, and with it accumulation.
            const std::optional<double> fixed =
                o.timeGiven ? std::optional<double>(o.time) : range ? std::optional<double>(0.0) : std::nullopt;
            animator.advance(*scene, runner, app::frameTime(f, o.fps, fixed), f);
        }
        runner.renderFrame();
        double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        const bool milestone = frames <= 20 || (f + 1) % std::max(1u, frames / 10) == 0 || f + 1 == frames;
        if (tty)
            std::fprintf(stderr, "\rframe %u/%u  %.1f ms/frame   ", f + 1, frames, ms);
        else if (milestone)
            std::fprintf(stderr, "frame %u/%u  %.1f ms/frame (CPU, GPU runs behind)\n", f + 1, frames, ms);
    }
    runner.finish();
    double totalMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (tty) std::fprintf(stderr, "\n");
    std::fprintf(stderr, "done: %u frames in %.1f ms (%.2f ms/frame)\n", frames, totalMs, totalMs / frames);

    // Measurements (e.g. ErrorMeasure's MAPE) of the last frame.
    const std::map<std::string, double> planned = app::planMetrics(*runner.plan());
    nlohmann::json metrics = nlohmann::json::object();
    for (const auto& [key, value] : planned) {
        metrics[key] = value;
        std::printf("%s = %.6g\n", key.c_str(), value);
    }
    if (!metrics.empty()) profiler.setMetadata("metrics", metrics);
    for (const std::string& w : app::truncationWarnings(planned))
        std::fprintf(stderr, "ghost-render: warning: %s\n", w.c_str());

    ensureDirectory(o.outDir);
    if (range) {
        writePartials(runner, planned, partialOutputs, *range, partialRunIdentity(o, graph, res), o.outDir);
        return finishRun(o, runner, profiler, graph, *device);
    }
    for (const fs::path& file : app::writeOutputs(runner, o.outDir)) std::printf("wrote %s\n", file.string().c_str());
    return finishRun(o, runner, profiler, graph, *device);
}

int finishRun(const Options& o, graph::GraphRunner& runner, Profiler& profiler, const graph::RenderGraph& graph,
              gpu::Device& device) {
    if (!o.profileFile.empty()) {
        profiler.writeCapture(o.profileFile);
        std::printf("wrote %s\n", o.profileFile.c_str());
        for (const auto& pp : runner.plan()->passes()) {
            auto s = profiler.stats(graph::ExecutionPlan::eventName(graph.name(), pp.name, "gpu_time"));
            std::printf("  %-20s gpu median %8.3f ms  (min %.3f, max %.3f, %zu frames)\n", pp.name.c_str(), s.median,
                        s.min, s.max, s.count);
        }
    }
    if (!o.traceFile.empty()) {
        profiler.writeTrace(o.traceFile);
        std::printf("wrote %s\n", o.traceFile.c_str());
    }
    if (o.validation && device.validationMessageCount() > 0) {
        std::fprintf(stderr, "ghost-render: %llu validation messages\n",
                     static_cast<unsigned long long>(device.validationMessageCount()));
        return 2;
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        passes::registerBuiltinPasses();
        Options o;
        Cli cli("ghost-render",
                "Renders a render graph headless and writes its outputs (EXR, PNG preview), a profile and a trace.");
        cli.option("--graph", o.graphFile, "FILE", "graph file (JSON), e.g. graphs/test_pattern.json")
            .option("--scene", o.sceneFile, "FILE", "scene file (JSON)")
            .option("--frames", o.frames, "N", "frames to render (default 1)")
            .positive()
            .option("--spp", o.spp, "N", "samples per pixel: sets the 'spp' property of every pass that has one")
            .option("--set", o.sets, "PASS.PROPERTY=VALUE",
                    "set a pass property (repeatable; VALUE is JSON or a bare word, e.g. --set Blur.radius=4)")
            .option("--res", o.res, "WxH", "output resolution (default: the scene's render.resolution, else 256x256)")
            .option("--fps", o.fps, "N", "frames per second of scene time: frame f renders time f / fps (default 24)")
            .option("--sample-range", o.sampleRange, "A:B",
                    "render frames A .. B-1 of the frame sequence at one time (--time, default 0) and write each\n"
                    "                             accumulated output as a partial sum for ghost-merge (split references)")
            .option("--time", o.time, "SECONDS",
                    "render every frame at this scene time (references of animated scenes)")
            .option("--seed", o.seed, "N", "random seed; the same seed and device give the same images")
            .option("--out", o.outDir, "DIR", "where outputs go (default out/)")
            .option("--profile", o.profileFile, "FILE", "write a profile capture (Falcor's JSON layout)")
            .option("--trace", o.traceFile, "FILE", "write Chrome trace events (open in Perfetto)")
            .option("--warmup", o.warmup, "N", "frames left out of the profile (default 2 when more than 4 frames)")
            .flag("--validation", o.validation, "enable Vulkan validation; any message makes the exit code 2")
            .option("--device", o.deviceName, "NAME", "pick the device whose name contains NAME (or GHOST_DEVICE)")
            .flag("--list-passes", o.listPasses, "list the pass types and exit")
            .flag("--properties", o.listProperties,
                  "with --list-passes: each pass's properties (type, default, allowed values, description)")
            .option("--format", o.format, "text|markdown", "with --properties: plain text (default) or Markdown tables")
            .flag("--dump-plan", o.dumpPlan, "print the compiled execution plan");
        if (!cli.parse(argc, argv)) return 0;
        o.warmupGiven = cli.given("--warmup");
        o.timeGiven = cli.given("--time");
        o.resGiven = cli.given("--res");
        o.framesGiven = cli.given("--frames");
        // 0 is the "not given" value; given, it must be what a graph file's "spp" accepts (0 is refused there too).
        if (cli.given("--spp") && o.spp == 0)
            fail("option --spp: expected a positive number of samples per pixel (1 or more), got 0");
        return run(o);
    } catch (const Error& e) {
        std::fprintf(stderr, "ghost-render: %s\n", e.what());
        return 1;
    } catch (const std::exception& e) {  // a failure without a message of ours: still an error, never an abort
        std::fprintf(stderr, "ghost-render: unexpected error: %s\n", e.what());
        return 1;
    }
}
