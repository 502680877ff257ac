#include "graph/GraphFile.h"

#include <algorithm>

#include "core/File.h"
#include "core/JsonReader.h"

namespace ghost::graph {

namespace fs = std::filesystem;
using nlohmann::json;

RenderGraph graphFromJson(const json& j, const std::string& file) {
    const std::string where = "graph '" + file + "'";
    if (!j.is_object()) fail(where, ": expected a JSON object at the top level");
    JsonReader r(j, where, "");
    RenderGraph g(r.requireString("name"));
    g.setSourceFile(file);
    g.setDescription(r.getString("description", ""));

    const json* passes = r.array("passes");
    if (!passes) r.failAt("passes", "missing (expected an array of {name, type, properties})");
    for (size_t i = 0; i < passes->size(); ++i) {
        JsonReader p = r.element("passes", i);
        const std::string name = p.requireString("name"), type = p.requireString("type");
        const json* props = p.raw("properties");
        if (props && !props->is_object()) p.failAt("properties", "expected an object");
        p.finish();
        g.addPass(name, type, props ? Properties(*props) : Properties());
    }
    if (const json* edges = r.array("edges")) {
        for (size_t i = 0; i < edges->size(); ++i) {
            JsonReader e = r.element("edges", i);
            const std::string from = e.requireString("from"), to = e.requireString("to");
            const bool history = e.getBool("history", false);
            e.finish();
            g.addEdge(from, to, history);
        }
    }
    if (const json* outs = r.array("outputs")) {
        for (size_t i = 0; i < outs->size(); ++i) {
            if (!(*outs)[i].is_string())
                r.failAt("outputs[" + std::to_string(i) + "]", "expected a \"Pass.field\" string, got " + (*outs)[i].dump());
            g.markOutput((*outs)[i].get<std::string>());
        }
    }
    r.finish();
    return g;
}

RenderGraph loadGraph(const fs::path& path) {
    if (!fs::exists(path)) fail("graph '", path.string(), "': file not found");
    const std::string text = readTextFile(path);
    json j;
    try {
        j = json::parse(text);
    } catch (const json::parse_error& e) {
        fail("graph '", path.string(), "': invalid JSON: ", e.what());
    } catch (const json::out_of_range&) {
        fail("graph '", path.string(), "': ", describeJsonOutOfRange(text));
    }
    return graphFromJson(j, path.string());
}

json graphToJson(const RenderGraph& g) {
    json j = json::object();
    j["name"] = g.name();
    if (!g.description().empty()) j["description"] = g.description();
    json passes = json::array();
    for (const auto& n : g.passes())
        passes.push_back({{"name", n.name}, {"type", n.type}, {"properties", g.currentProperties(n).json()}});
    j["passes"] = passes;
    json edges = json::array();
    for (const auto& e : g.edges()) {
        json edge = {{"from", e.from()}, {"to", e.to()}};
        if (e.history) edge["history"] = true;  // written only when set, so plain edges stay two keys
        edges.push_back(edge);
    }
    j["edges"] = edges;
    json outs = json::array();
    for (const auto& o : g.outputs()) outs.push_back(o.str());
    j["outputs"] = outs;
    return j;
}

std::string graphToText(const RenderGraph& g) { return graphToJson(g).dump(2) + "\n"; }

void saveGraph(const RenderGraph& g, const fs::path& path) { writeTextFile(path, graphToText(g)); }

std::vector<fs::path> graphFilesIn(const fs::path& dir) {
    std::vector<fs::path> files;
    if (fs::is_directory(dir))
        for (const auto& e : fs::directory_iterator(dir))
            if (e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}

}  // namespace ghost::graph
