#include "CompareOptions.h"

#include <algorithm>
#include <set>
#include <sstream>

#include "core/Error.h"
#include "graph/GraphFile.h"
#include "scene/SceneFile.h"

namespace ghost::compare {

namespace fs = std::filesystem;

void declareOptions(Cli& cli, CompareOptions& o) {
    cli.option("--scene", o.scenes, "FILE", "scene file (JSON); repeat for several scenes")
        .option("--graphs", o.graphs, "A,B,...",
                "methods: graph names in graphs/ or .json files (default " + o.graphs + ")")
        .option("--res", o.res, "WxH", "resolution (default 160x90)")
        .option("--frames", o.frames, "N", "frames every method renders (default 8)")
        .positive()
        .flag("--equal-time", o.equalTime,
              "null_scattering gets the paths per pixel that match another method's GPU time, once per method (default)")
        .flag("--equal-frames", o.equalFrames,
              "every method renders the same frames, null_scattering at 1 path per pixel")
        .option("--time", o.time, "SECONDS", "render every frame at this scene time (default: frame f at f / fps)")
        .option("--fps", o.fps, "N", "frames per second of scene time (default 24)")
        .option("--reference", o.reference, "auto|FILE.exr",
                "auto: render graphs/reference.json per frame time (cached); or an EXR")
        .option("--reference-spp", o.referenceSpp, "N", "paths per pixel of an auto reference (default 256)")
        .positive()
        .option("--cache", o.cacheDir, "DIR", "where auto references are cached (default <build>/reference-cache)")
        .option("--set", o.sets, "PASS.PROPERTY=VALUE",
                "set a property in every method graph that has the pass (repeatable)")
        .option("--reference-set", o.referenceSets, "PASS.PROPERTY=VALUE",
                "set a property of the auto reference's graph, graphs/reference.json (repeatable; part of the "
                "cache key): e.g. PathTracer.maxBounces=1 when the methods render fewer bounces than the scene")
        .option("--exposure", o.exposure, "STOPS",
                "exposure of every PNG in the report (ACES tone curve, sRGB; default 0)")
        .option("--seed", o.seed, "N", "random seed of the methods (the reference uses another stream)")
        .option("--device", o.deviceName, "NAME", "pick the device whose name contains NAME (or GHOST_DEVICE)")
        .option("--out", o.outDir, "DIR", "where results.json/csv, report.md/html and the images go (required)");
}

std::vector<PropertyOverride> checkOptions(CompareOptions& o, const Cli& cli) {
    o.timeGiven = cli.given("--time");
    return checkOptions(o);
}

std::vector<PropertyOverride> checkOptions(CompareOptions& o) {
    if (o.scenes.empty()) fail("option --scene FILE is required (see --help)");
    if (o.outDir.empty()) fail("option --out DIR is required (see --help)");
    if (o.equalTime && o.equalFrames) fail("options --equal-time and --equal-frames exclude each other");
    if (o.frames == 0) fail("option --frames: expected a positive integer, got 0");
    if (!(o.fps > 0.f)) fail("option --fps: expected a positive number, got ", o.fps);
    if (o.timeGiven && !(o.time >= 0.f)) fail("option --time: expected a non-negative number of seconds, got ", o.time);
    if (o.referenceSpp == 0) fail("option --reference-spp: expected a positive integer, got 0");
    if (o.reference != "auto") {
        if (fs::path(o.reference).extension() != ".exr")
            fail("option --reference: expected 'auto' or an .exr file, got '", o.reference, "'");
        if (!fs::is_regular_file(o.reference)) fail("option --reference: file '", o.reference, "' not found");
    }
    std::vector<PropertyOverride> overrides;
    for (const auto& s : o.sets) overrides.push_back(parsePropertyOverride(s));
    if (!o.referenceSets.empty() && o.reference != "auto")
        fail("option --reference-set: only an auto reference has a graph to set (--reference is '", o.reference, "')");
    o.referenceOverrides.clear();
    for (const auto& s : o.referenceSets) o.referenceOverrides.push_back(parsePropertyOverride(s, "--reference-set"));
    return overrides;
}

std::vector<MethodSpec> resolveGraphs(const std::string& list, const fs::path& graphDir) {
    std::vector<MethodSpec> methods;
    std::set<std::string> seen;
    std::stringstream ss(list);
    std::string item;
    while (std::getline(ss, item, ',')) {
        if (item.empty()) fail("option --graphs: empty name in '", list, "'");
        MethodSpec m;
        const bool isFile = item.find('/') != std::string::npos || fs::path(item).extension() == ".json";
        m.file = isFile ? fs::path(item) : graphDir / (item + ".json");
        m.name = m.file.stem().string();
        if (!fs::is_regular_file(m.file)) {
            if (isFile) fail("option --graphs: graph file '", item, "' not found");
            std::string names;
            for (const auto& f : graph::graphFilesIn(graphDir))
                names += (names.empty() ? "" : ", ") + f.stem().string();
            fail("option --graphs: unknown graph '", item, "' (graphs in ", graphDir.string(), ": ", names, ")");
        }
        if (!seen.insert(m.name).second) fail("option --graphs: method '", m.name, "' given twice");
        methods.push_back(m);
    }
    if (methods.empty()) fail("option --graphs: expected at least one graph");
    return methods;
}

void checkScenes(const std::vector<std::string>& scenes) {
    std::set<std::string> stems;
    for (const auto& s : scenes) {
        if (!fs::is_regular_file(s)) fail("option --scene: scene file '", s, "' not found");
        loadSceneFile(s);  // errors name the file and the key
        if (!stems.insert(fs::path(s).stem().string()).second)
            fail("option --scene: two scenes named '", fs::path(s).stem().string(), "' (their outputs would collide)");
    }
}

}  // namespace ghost::compare
