// ghost-bench-restir: per-pass GPU time of the three methods side by side in one run (docs/algorithms.md section 5:
// where the paper says the difference shows). For every scene and graph (default: ghost_restir, baseline,
// null_scattering on cloud, explosion, plume, street_smoke, cloud_128, cloud_512) it renders `--frames` frames
// at `--res` (default 256x144) after the first frame (kernel compilation and history build-up), and prints
// the median GPU ms of every pass and of the frame, then the ratios measured in this run: Ghost / Baseline per
// scene, and per method the 512^3 cloud over the 128^3 one (the same cloud at 64x the voxels: null-scattering
// cost should stay nearly flat, the Baseline's regular tracking should grow). Frames render at time 0 (the
// scene's first frame) unless --fps is given. Each Ghost ReSTIR row also gives the frame in Null-Scattering paths per pixel (its
// frame ms over the null_scattering graph's, one path per pixel, in the same run) and what its reuse passes' shifts
// traced (segments per shift, GhostShift.glsl). --set PASS.PROP=V applies to every graph that has the pass (e.g.
// PathTracer.maxBounces and Initial.maxBounces); --variant NAME:PASS.PROP=V[,PASS.PROP=V] adds a row of the
// ghost_restir graph with those properties (e.g. retrace:Temporal.suffix=retrace,Spatial.suffix=retrace). --lanes
// compiles the kernels with GHOST_LANE_STATS and adds the SIMD lane occupancy of the Temporal and Spatial replays
// (GhostShift.glsl GHOST_COUNT_SHIFT_COST; the counting costs time, so compare times from runs without it).
// --whole-kernels follows each graph's row with one of it whose kernels are built whole rather than for the scene's
// kind (sceneKernelDefines; its frame in paths is against the path tracer's whole row). Not run by CI.
//
//   ghost-bench-restir [--res 256x144] [--frames 8] [--scenes a,b] [--graphs a,b] [--set P.Q=V]... [--variant ...]...
//                      [--lanes] [--whole-kernels] [--json FILE] [--device NAME]
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "GraphRun.h"
#include "PassLibrary.h"
#include "app/common/RenderSetup.h"
#include "core/Cli.h"
#include "core/Error.h"
#include "core/File.h"
#include "core/PropertyOverride.h"
#include "graph/GraphFile.h"
#include "scene/SceneGpu.h"

using namespace ghost;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> splitList(const std::string& s) {
    std::vector<std::string> out;
    std::istringstream in(s);
    for (std::string item; std::getline(in, item, ',');)
        if (!item.empty()) out.push_back(item);
    return out;
}

std::string oneDecimal(double v) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.1f", v);
    return buf;
}

struct Run {
    double frameMs = 0;
    std::vector<std::pair<std::string, double>> passMs;  // in graph order
    std::map<std::string, double> metrics;               // the passes' metrics after the last frame
};

// One row: a graph file with property overrides (--set, then the variant's).
struct GraphSpec {
    std::string name;  // "ghost_restir" or "ghost_restir[variant]"
    fs::path file;
    std::vector<PropertyOverride> overrides;
    bool whole = false;  // --whole-kernels' row: every kernel built whole, not for the scene's kind
};

Run benchGraph(const gpu::DevicePtr& device, const fs::path& sceneFile, const GraphSpec& spec, Resolution res,
               uint32_t frames, float fps) {
    auto scene = app::loadSceneOnDevice(device, sceneFile, &res);
    graph::RenderGraph g = graph::loadGraph(spec.file);
    for (const auto& o : spec.overrides)
        if (g.findPass(o.pass)) g.overrideProperty(o);
    compare::GraphRunRequest req;
    for (uint32_t f = 0; f <= frames; ++f) req.times.push_back(fps > 0.f ? double(f) / double(fps) : 0.0);
    req.readEveryFrame = false;
    req.label = sceneFile.stem().string() + "/" + spec.name;
    setSceneKernelSpecialization(!spec.whole);
    const auto r = compare::runGraph(device, *scene, g, res, req);
    setSceneKernelSpecialization(true);
    Run run;
    run.frameMs = compare::medianGpuMs(r.timings);  // leaves the first frame out
    for (const auto& node : g.passes())
        if (r.timings.front().passMs.count(node.name))
            run.passMs.emplace_back(node.name, compare::medianPassMs(r.timings, node.name));
    run.metrics = r.metrics;
    return run;
}

int run(int argc, char** argv) {
    Resolution res{256, 144};
    uint32_t frames = 8;
    float fps = 0.f;
    std::string scenes = "cloud,explosion,plume,street_smoke,cloud_128,cloud_512";
    std::string graphs = "ghost_restir,baseline,null_scattering";
    std::string jsonFile, deviceName;
    std::vector<std::string> sets, variants;
    bool lanes = false, wholeKernels = false;
    Cli cli("ghost-bench-restir", "Per-pass GPU time of Ghost ReSTIR, the Baseline and Null-Scattering, side by side.");
    cli.option("--res", res, "WxH", "resolution (default 256x144)")
        .option("--frames", frames, "N", "frames measured after the first (default 8)")
        .option("--fps", fps, "N", "frame f at scene time f / fps (default: every frame at time 0)")
        .option("--scenes", scenes, "A,B", "scene names in scenes/ (default " + scenes + ")")
        .option("--graphs", graphs, "A,B", "graph names in graphs/ (default " + graphs + ")")
        .option("--set", sets, "PASS.PROPERTY=VALUE", "set a pass property in every graph that has the pass (repeatable)")
        .option("--variant", variants, "NAME:PASS.PROPERTY=VALUE[,...]",
                "also measure the ghost_restir graph with these properties, as row ghost_restir[NAME] (repeatable)")
        .flag("--lanes", lanes, "compile with GHOST_LANE_STATS and print the replays' SIMD lane occupancy")
        .flag("--whole-kernels", wholeKernels,
              "after each graph, a row of it with every kernel built whole instead of for the scene's kind "
              "(sceneKernelDefines), in the same run")
        .option("--json", jsonFile, "FILE", "also write the figures as JSON")
        .option("--device", deviceName, "NAME", "the device whose name contains NAME");
    if (!cli.parse(argc, argv)) return 0;
    if (frames == 0) fail("option --frames: expected a positive integer, got 0");
    const fs::path source(GHOST_SOURCE_DIR);
    std::vector<fs::path> sceneFiles;
    std::vector<GraphSpec> graphSpecs;
    std::vector<PropertyOverride> common;
    for (const auto& text : sets) common.push_back(parsePropertyOverride(text, "--set"));
    for (const auto& s : splitList(scenes)) {
        sceneFiles.push_back(source / "scenes" / (s + ".json"));
        if (!fs::is_regular_file(sceneFiles.back()))
            fail("option --scenes: no scene '", s, "' (", sceneFiles.back().string(), " not found)");
    }
    for (const auto& g : splitList(graphs)) {
        graphSpecs.push_back({g, source / "graphs" / (g + ".json"), common});
        if (!fs::is_regular_file(graphSpecs.back().file))
            fail("option --graphs: no graph '", g, "' (", graphSpecs.back().file.string(), " not found)");
    }
    for (const auto& v : variants) {
        const size_t colon = v.find(':');
        if (colon == std::string::npos || colon == 0 || colon + 1 == v.size())
            fail("option --variant '", v, "': expected NAME:PASS.PROPERTY=VALUE[,PASS.PROPERTY=VALUE...]");
        GraphSpec spec{"ghost_restir[" + v.substr(0, colon) + "]", source / "graphs/ghost_restir.json", common};
        for (const auto& item : splitList(v.substr(colon + 1)))
            spec.overrides.push_back(parsePropertyOverride(item, "--variant"));
        graphSpecs.push_back(spec);
    }
    if (wholeKernels) {
        std::vector<GraphSpec> both;
        for (const GraphSpec& spec : graphSpecs) {
            both.push_back(spec);
            both.push_back(spec);
            both.back().name += "[whole]";
            both.back().whole = true;
        }
        graphSpecs = std::move(both);
    }
    if (sceneFiles.empty() || graphSpecs.empty()) fail("options --scenes and --graphs: expected at least one name each");
    // An override no measured graph has a pass for would be dropped without a word: refuse it (--set: no graph has
    // the pass; a variant's: ghost_restir has not).
    std::vector<graph::RenderGraph> loaded;
    for (const GraphSpec& spec : graphSpecs) loaded.push_back(graph::loadGraph(spec.file));
    for (const PropertyOverride& o : common)
        if (std::none_of(loaded.begin(), loaded.end(), [&](const auto& g) { return g.findPass(o.pass) != nullptr; }))
            fail("option ", o.option, ": no measured graph has a pass '", o.pass, "'");
    for (size_t i = 0; i < graphSpecs.size(); ++i)
        for (size_t k = common.size(); k < graphSpecs[i].overrides.size(); ++k)
            if (!loaded[i].findPass(graphSpecs[i].overrides[k].pass))
                fail("option ", graphSpecs[i].overrides[k].option, ": graphs/ghost_restir.json has no pass '",
                     graphSpecs[i].overrides[k].pass, "'");

    gpu::DeviceDesc desc;
    desc.nameFilter = deviceName;
    gpu::DevicePtr device = gpu::Device::create(desc);
    if (lanes) device->shaderCompiler().addDeviceDefine({"GHOST_LANE_STATS", ""});
    passes::registerBuiltinPasses();
    std::printf("device: %s (%s %s); %ux%u, median of %u frames after the first, GPU ms\n\n", device->info().name.c_str(),
                device->info().driverName.c_str(), device->info().driverInfo.c_str(), res.width, res.height, frames);

    std::map<std::string, std::map<std::string, Run>> results;  // scene -> graph -> run
    nlohmann::json json = {{"device", device->info().name}, {"resolution", {res.width, res.height}}, {"frames", frames}};
    std::printf("| scene | graph | frame | passes | segments per shift (Temporal, Spatial) |\n|---|---|---|---|---|\n");
    for (const fs::path& sf : sceneFiles)
        for (const GraphSpec& spec : graphSpecs) {
            const std::string scene = sf.stem().string(), graph = spec.name;
            try {
                Run r = benchGraph(device, sf, spec, res, frames, fps);
                std::string passes;
                nlohmann::json jp = nlohmann::json::object();
                for (const auto& [name, ms] : r.passMs) {
                    passes += (passes.empty() ? "" : ", ") + name + " " + oneDecimal(ms);
                    jp[name] = ms;
                }
                auto metric = [&](const std::string& k) { return r.metrics.count(k) ? r.metrics.at(k) : -1.0; };
                const double segT = metric("Temporal.segmentsPerShift"), segS = metric("Spatial.segmentsPerShift");
                std::string seg = segT < 0 && segS < 0 ? "" : oneDecimal(segT) + ", " + oneDecimal(segS);
                const double laneT = metric("Temporal.laneOccupancy"), laneS = metric("Spatial.laneOccupancy");
                if (laneT >= 0 || laneS >= 0)
                    seg += "; lane occupancy " + oneDecimal(100 * laneT) + "%, " + oneDecimal(100 * laneS) + "%";
                if (const double lanePT = metric("PathTracer.laneOccupancy"); lanePT >= 0)
                    seg += "lane occupancy " + oneDecimal(100 * lanePT) + "% (PathTracer)";
                std::printf("| %s | %s | %.1f | %s | %s |\n", scene.c_str(), graph.c_str(), r.frameMs, passes.c_str(),
                            seg.c_str());
                json["runs"].push_back({{"scene", scene},
                                        {"graph", graph},
                                        {"frame_ms", r.frameMs},
                                        {"pass_ms", jp},
                                        {"segments_per_shift", {{"Temporal", segT}, {"Spatial", segS}}}});
                results[scene][graph] = r;
            } catch (const Error& e) {
                std::printf("| %s | %s | failed: %s | |\n", scene.c_str(), graph.c_str(), e.what());
            }
            std::fflush(stdout);
        }

    auto have = [&](const std::string& s, const std::string& g) { return results.count(s) && results[s].count(g); };
    std::printf("\n| scene | Ghost ms | Baseline ms | Ghost / Baseline |\n|---|---|---|---|\n");
    for (const auto& [scene, byGraph] : results)
        if (have(scene, "ghost_restir") && have(scene, "baseline")) {
            const double a = results[scene]["ghost_restir"].frameMs, b = results[scene]["baseline"].frameMs;
            std::printf("| %s | %.1f | %.1f | %.2fx |\n", scene.c_str(), a, b, a / b);
        }
    // Ghost ReSTIR frames in Null-Scattering paths per pixel (the null_scattering graph renders one per frame; a
    // [whole] row against the path tracer's [whole] row).
    bool header = false;
    for (const auto& [scene, byGraph] : results) {
        for (const auto& [graph, run] : byGraph) {
            if (graph.rfind("ghost_restir", 0) != 0) continue;
            const std::string nsGraph = graph.ends_with("[whole]") ? "null_scattering[whole]" : "null_scattering";
            if (!have(scene, nsGraph)) continue;
            const double ns = results[scene][nsGraph].frameMs;
            if (!header) std::printf("\n| scene | graph | frame / Null-Scattering 1 spp |\n|---|---|---|\n");
            header = true;
            std::printf("| %s | %s | %.1f |\n", scene.c_str(), graph.c_str(), run.frameMs / ns);
        }
    }
    std::printf("\n| graph | cloud_128 ms | cloud_512 ms | 512 / 128 |\n|---|---|---|---|\n");
    for (const GraphSpec& spec : graphSpecs) {
        const std::string& graph = spec.name;
        if (!have("cloud_128", graph) || !have("cloud_512", graph)) continue;
        const double a = results["cloud_128"][graph].frameMs, b = results["cloud_512"][graph].frameMs;
        std::printf("| %s | %.1f | %.1f | %.2fx |\n", graph.c_str(), a, b, b / a);
    }
    if (!jsonFile.empty()) writeTextFile(jsonFile, json.dump(2) + "\n");
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "ghost-bench-restir: %s\n", e.what());
        return 1;
    }
}
