#include "Reference.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "GraphRun.h"
#include "app/common/RenderSetup.h"
#include "core/Error.h"
#include "core/File.h"
#include "core/Hash.h"
#include "graph/GraphFile.h"

namespace ghost::compare {

namespace fs = std::filesystem;

const std::string& ReferenceCache::codeHash(const fs::path& graphFile) {
    static std::map<std::string, std::string> hashes;
    std::string& hash = hashes[graphFile.string()];
    if (!hash.empty()) return hash;
    const fs::path source(GHOST_SOURCE_DIR);
    std::vector<fs::path> dirs = {source / "shaders"};
    const graph::RenderGraph g = graph::loadGraph(graphFile);
    for (const auto& node : g.passes()) dirs.push_back(source / "passes" / node.type);
    std::vector<fs::path> files;
    for (const fs::path& dir : dirs) {
        if (!fs::is_directory(dir)) continue;
        for (const auto& e : fs::recursive_directory_iterator(dir))
            if (e.is_regular_file()) files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    files.erase(std::unique(files.begin(), files.end()), files.end());
    Hasher h;
    for (const fs::path& f : files) h.add(fs::relative(f, source).generic_string()).add(readTextFile(f));
    return hash = h.hex();
}

std::string ReferenceCache::key(const std::string& sceneHash, const ReferenceSettings& s, double time) {
    char timeText[32];
    std::snprintf(timeText, sizeof(timeText), "%.6f", time);
    Hasher h;
    h.add(std::string_view("ghost-compare reference v2"));
    h.add(sceneHash).add(readTextFile(s.graphFile)).add(uint64_t(s.spp)).add(uint64_t(s.seed));
    h.add(uint64_t(s.res.width)).add(uint64_t(s.res.height)).add(std::string_view(timeText));
    for (const PropertyOverride& o : s.overrides) h.add(o.pass).add(o.property).add(o.value.dump());
    h.add(codeHash(s.graphFile));
    return h.hex();
}

Reference ReferenceCache::get(const gpu::DevicePtr& device, Scene& scene, const ReferenceSettings& settings,
                              const std::string& sceneHash, double time, const std::string& label) {
    Reference ref;
    ref.time = time;
    ref.key = key(sceneHash, settings, time);
    ref.file = mDir / (ref.key + ".exr");
    const fs::path meta = mDir / (ref.key + ".json");
    if (fs::is_regular_file(ref.file) && fs::is_regular_file(meta)) {
        ref.image = readExr(ref.file);
        ref.spp = nlohmann::json::parse(readTextFile(meta)).value("spp", 0u);
        ref.cached = true;
        std::fprintf(stderr, "  %s: reference at t = %.3f s from the cache (%s, %u paths per pixel)\n", label.c_str(),
                     time, ref.file.string().c_str(), ref.spp);
        return ref;
    }
    ref.image = renderReference(device, scene, settings, time, label, ref.spp);
    ensureDirectory(mDir);
    // Written under a temporary name, then renamed: an interrupted run never leaves a half-written entry.
    const fs::path tmp = mDir / (ref.key + ".tmp.exr");
    writeExr(tmp, ref.image);
    fs::rename(tmp, ref.file);
    nlohmann::json info = {{"scene", scene.desc().sourceFile.string()},
                           {"time", time},
                           {"spp", ref.spp},
                           {"resolution", {settings.res.width, settings.res.height}},
                           {"graph", settings.graphFile.string()},
                           {"set", [&] {
                                std::vector<std::string> sets;
                                for (const auto& o : settings.overrides) sets.push_back(o.option);
                                return sets;
                            }()},
                           {"seed", settings.seed}};
    writeTextFile(meta, info.dump(2) + "\n");
    return ref;
}

Image renderReference(const gpu::DevicePtr& device, Scene& scene, const ReferenceSettings& settings, double time,
                      const std::string& label, uint32_t& spp) {
    graph::RenderGraph graph = app::loadConfiguredGraph(settings.graphFile, 0, settings.overrides);
    // The graph's own paths per pixel per frame (fewer when fewer are asked for), over as many frames as needed.
    uint32_t perFrame = 0;
    for (const auto& node : graph.passes()) {
        Properties p = graph.currentProperties(node);
        if (p.has("spp")) perFrame = p.get<uint32_t>("spp", 0u);
    }
    if (perFrame == 0)
        fail(graph.label(), ": no pass has an 'spp' property, so the reference's paths cannot be counted");
    if (settings.spp < perFrame) {
        perFrame = settings.spp;
        app::applySpp(graph, perFrame);
    }
    const uint32_t frames = (settings.spp + perFrame - 1) / perFrame;
    spp = frames * perFrame;
    std::fprintf(stderr, "  %s: rendering the reference at t = %.3f s: %u frames of %u paths per pixel\n",
                 label.c_str(), time, frames, perFrame);
    GraphRunRequest request;
    request.times.assign(frames, time);
    request.seed = settings.seed;
    request.readEveryFrame = false;
    request.label = label + "/reference";
    return runGraph(device, scene, graph, settings.res, request).images.back();
}

Reference loadReferenceFile(const fs::path& file, Resolution res) {
    Reference ref;
    ref.image = readExr(file);
    ref.file = file;
    if (ref.image.width != res.width || ref.image.height != res.height)
        fail("option --reference: '", file.string(), "' is ", ref.image.width, "x", ref.image.height,
             ", the comparison renders ", res.width, "x", res.height, " (--res)");
    return ref;
}

}  // namespace ghost::compare
