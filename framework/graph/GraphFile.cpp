#include "graph/GraphFile.h"

#include "core/File.h"

namespace ghost::graph {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

void rejectUnknownKeys(const json& obj, std::initializer_list<const char*> known, const std::string& where) {
    for (auto it = obj.begin(); it != obj.end(); ++it) {
        bool ok = false;
        for (const char* k : known) ok |= it.key() == k;
        if (!ok) {
            std::string list;
            for (const char* k : known) list += (list.empty() ? "" : ", ") + std::string(k);
            fail(where, ": unknown key '", it.key(), "' (expected: ", list, ")");
        }
    }
}

const json& member(const json& obj, const char* key, const std::string& where) {
    auto it = obj.find(key);
    if (it == obj.end()) fail(where, ": missing key '", key, "'");
    return *it;
}

std::string stringAt(const json& obj, const char* key, const std::string& where) {
    const json& v = member(obj, key, where);
    if (!v.is_string()) fail(where, ".", key, ": expected a string, got ", v.dump());
    return v.get<std::string>();
}

}  // namespace

RenderGraph graphFromJson(const json& j, const std::string& file) {
    const std::string where = "graph '" + file + "'";
    if (!j.is_object()) fail(where, ": expected a JSON object at the top level");
    rejectUnknownKeys(j, {"name", "description", "passes", "edges", "outputs"}, where);
    RenderGraph g(stringAt(j, "name", where));
    g.setSourceFile(file);
    if (j.contains("description")) g.setDescription(stringAt(j, "description", where));

    const json& passes = member(j, "passes", where);
    if (!passes.is_array()) fail(where, ": 'passes' must be an array");
    for (size_t i = 0; i < passes.size(); ++i) {
        const std::string at = where + ": passes[" + std::to_string(i) + "]";
        const json& p = passes[i];
        if (!p.is_object()) fail(at, ": expected an object with name, type and properties");
        rejectUnknownKeys(p, {"name", "type", "properties"}, at);
        Properties props;
        if (p.contains("properties")) {
            if (!p["properties"].is_object()) fail(at, ".properties: expected an object");
            props = Properties(p["properties"]);
        }
        g.addPass(stringAt(p, "name", at), stringAt(p, "type", at), std::move(props));
    }
    if (j.contains("edges")) {
        const json& edges = j["edges"];
        if (!edges.is_array()) fail(where, ": 'edges' must be an array");
        for (size_t i = 0; i < edges.size(); ++i) {
            const std::string at = where + ": edges[" + std::to_string(i) + "]";
            if (!edges[i].is_object()) fail(at, ": expected {\"from\": ..., \"to\": ...}");
            rejectUnknownKeys(edges[i], {"from", "to"}, at);
            g.addEdge(stringAt(edges[i], "from", at), stringAt(edges[i], "to", at));
        }
    }
    if (j.contains("outputs")) {
        const json& outs = j["outputs"];
        if (!outs.is_array()) fail(where, ": 'outputs' must be an array of \"Pass.field\" strings");
        for (size_t i = 0; i < outs.size(); ++i) {
            if (!outs[i].is_string())
                fail(where, ": outputs[", i, "]: expected a \"Pass.field\" string, got ", outs[i].dump());
            g.markOutput(outs[i].get<std::string>());
        }
    }
    return g;
}

RenderGraph loadGraph(const fs::path& path) {
    if (!fs::exists(path)) fail("graph '", path.string(), "': file not found");
    json j;
    try {
        j = json::parse(readTextFile(path));
    } catch (const json::parse_error& e) {
        fail("graph '", path.string(), "': invalid JSON: ", e.what());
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
    for (const auto& e : g.edges()) edges.push_back({{"from", e.from()}, {"to", e.to()}});
    j["edges"] = edges;
    json outs = json::array();
    for (const auto& o : g.outputs()) outs.push_back(o.str());
    j["outputs"] = outs;
    return j;
}

std::string graphToText(const RenderGraph& g) { return graphToJson(g).dump(2) + "\n"; }

void saveGraph(const RenderGraph& g, const fs::path& path) { writeTextFile(path, graphToText(g)); }

}  // namespace ghost::graph
