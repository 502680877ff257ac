#include "Reference.h"

#include <algorithm>
#include <cmath>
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
    h.add(std::string_view("ghost-compare reference v3"));
    h.add(sceneHash).add(readTextFile(s.graphFile)).add(uint64_t(s.spp)).add(uint64_t(s.seed));
    h.add(uint64_t(s.res.width)).add(uint64_t(s.res.height)).add(std::string_view(timeText));
    for (const PropertyOverride& o : s.overrides) h.add(o.pass).add(o.property).add(o.value.dump());
    h.add(codeHash(s.graphFile));
    return h.hex();
}

namespace {

std::string hashOfFile(const fs::path& file) {
    const std::vector<uint8_t> bytes = readBinaryFile(file);
    return Hasher().add(bytes.data(), bytes.size()).hex();
}

// The .json's check of itself: a hash of its other fields (so that a flipped digit in, say, "spp" is found too).
std::string selfCheck(nlohmann::json meta) {
    meta.erase("check");
    return Hasher().add(std::string_view("reference entry")).add(meta.dump()).hex();
}

}  // namespace

std::string ReferenceCache::readEntry(Reference& ref, const fs::path& meta, const ReferenceSettings& settings) {
    if (!fs::is_regular_file(meta)) return "'" + meta.string() + "' is missing (an interrupted write?)";
    nlohmann::json info;
    try {
        info = nlohmann::json::parse(readTextFile(meta));
    } catch (const nlohmann::json::exception& e) {
        return "'" + meta.string() + "' is not valid JSON (" + e.what() + ")";
    }
    if (!info.is_object() || info.value("check", std::string()) != selfCheck(info))
        return "'" + meta.string() + "' does not match its own check hash (truncated or damaged)";
    if (info.value("key", std::string()) != ref.key || !info.contains("spp") || !info["spp"].is_number_unsigned() ||
        info["spp"].get<uint32_t>() < settings.spp || !info.contains("exr_hash"))
        return "'" + meta.string() + "' does not describe this entry (key, spp, exr_hash)";
    if (!fs::is_regular_file(ref.file)) return "'" + ref.file.string() + "' is missing";
    if (hashOfFile(ref.file) != info.value("exr_hash", std::string()))
        return "'" + ref.file.string() + "' does not match the hash that '" + meta.filename().string() +
               "' records (truncated or damaged)";
    try {
        ref.image = readExr(ref.file);
    } catch (const Error& e) {
        return e.what();
    }
    if (ref.image.width != settings.res.width || ref.image.height != settings.res.height)
        return "'" + ref.file.string() + "' has the wrong size";
    ref.spp = info["spp"].get<uint32_t>();
    return "";
}

Reference ReferenceCache::get(const gpu::DevicePtr& device, Scene& scene, const ReferenceSettings& settings,
                              const std::string& sceneHash, double time, const std::string& label) {
    Reference ref;
    ref.time = time;
    ref.key = key(sceneHash, settings, time);
    ref.file = mDir / (ref.key + ".exr");
    const fs::path meta = mDir / (ref.key + ".json");
    if (fs::exists(ref.file) || fs::exists(meta)) {
        std::string problem;
        try {
            problem = readEntry(ref, meta, settings);
        } catch (const std::exception& e) {  // a field of an unexpected type, an unreadable file
            problem = "'" + meta.string() + "' cannot be read (" + e.what() + ")";
        }
        if (problem.empty()) {
            ref.cached = true;
            std::fprintf(stderr, "  %s: reference at t = %.3f s from the cache (%s, %u paths per pixel)\n",
                         label.c_str(), time, ref.file.string().c_str(), ref.spp);
            return ref;
        }
        std::fprintf(stderr, "  %s: warning: ignoring the reference cache entry %s: %s; rendering it anew\n",
                     label.c_str(), ref.key.c_str(), problem.c_str());
    }
    ref.image = renderReference(device, scene, settings, time, label, ref.spp);
    // The entry is visible once its .exr is: the .json (with the .exr's hash) is published first, each through a
    // unique temporary and a rename. Runs that render the same entry at once each publish it whole; the last wins.
    const std::vector<uint8_t> exr = encodeExr(ref.file, {{"", &ref.image}});
    nlohmann::json info = {{"key", ref.key},
                           {"scene", scene.desc().sourceFile.string()},
                           {"time", time},
                           {"spp", ref.spp},
                           {"resolution", {settings.res.width, settings.res.height}},
                           {"graph", settings.graphFile.string()},
                           {"set", [&] {
                                std::vector<std::string> sets;
                                for (const auto& o : settings.overrides) sets.push_back(o.option);
                                return sets;
                            }()},
                           {"seed", settings.seed},
                           {"exr_hash", Hasher().add(exr.data(), exr.size()).hex()}};
    info["check"] = selfCheck(info);
    writeTextFile(meta, info.dump(2) + "\n");
    writeBinaryFileAtomic(ref.file, exr.data(), exr.size());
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
    // Radiance is finite and non-negative: a NaN or negative texel would give meaningless errors (MAPE nan or < 0).
    static const char* kChannels[] = {"R", "G", "B"};
    for (uint32_t y = 0; y < ref.image.height; ++y)
        for (uint32_t x = 0; x < ref.image.width; ++x)
            for (int c = 0; c < 3; ++c) {
                const float v = ref.image.pixel(x, y)[c];
                if (!std::isfinite(v) || v < 0.f)
                    fail("option --reference: '", file.string(), "': texel (", x, ", ", y, ") channel ", kChannels[c],
                         " is ", v, "; expected finite, non-negative radiance");
            }
    return ref;
}

}  // namespace ghost::compare
