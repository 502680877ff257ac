#include <gtest/gtest.h>

#include <filesystem>

#include "GpuTestEnv.h"
#include "PassLibrary.h"
#include "core/File.h"
#include "graph/GraphCompiler.h"
#include "graph/GraphFile.h"

using namespace ghost;
using namespace ghost::graph;
namespace fs = std::filesystem;

namespace {

std::string loadError(const std::string& text) {
    fs::path p = test::tempDir("graphfile") / "bad.json";
    writeTextFile(p, text);
    try {
        loadGraph(p);
    } catch (const Error& e) {
        return e.what();
    }
    ADD_FAILURE() << "expected an error for: " << text;
    return "";
}

}  // namespace

TEST(GraphFile, EveryShippedGraphRoundTripsExactly) {
    auto files = graphFilesIn(fs::path(GHOST_SOURCE_DIR) / "graphs");
    ASSERT_FALSE(files.empty());
    for (const auto& f : files) {
        SCOPED_TRACE(f.string());
        RenderGraph g = loadGraph(f);
        EXPECT_EQ(graphToText(g), readTextFile(f)) << "save(load(file)) differs from the file";
        // Save to disk and load again: same graph, same text.
        fs::path copy = test::tempDir("roundtrip") / f.filename();
        saveGraph(g, copy);
        EXPECT_EQ(graphToText(loadGraph(copy)), readTextFile(f));
    }
}

TEST(GraphFile, GraphFilesInListsTheJsonFilesOfAFolderSorted) {
    const fs::path dir = test::tempDir("graphfiles");
    for (const char* name : {"b.json", "a.json", "notes.txt"}) writeTextFile(dir / name, "{}");
    fs::create_directories(dir / "sub");
    writeTextFile(dir / "sub" / "c.json", "{}");
    EXPECT_EQ(graphFilesIn(dir), (std::vector<fs::path>{dir / "a.json", dir / "b.json"})) << "not recursive";
    EXPECT_TRUE(graphFilesIn(dir / "missing").empty());
}

class GraphFileGpu : public test::GpuTest {};

TEST_F(GraphFileGpu, EveryShippedGraphSavesIdenticallyAfterItsPassesAreBuilt) {
    // Each pass's properties() must mirror what it was constructed from, so a graph saved from the editor loads
    // back identically. Passes that need a scene are compiled only once scenes exist; skip those that say so.
    passes::registerBuiltinPasses();
    for (const auto& f : graphFilesIn(fs::path(GHOST_SOURCE_DIR) / "graphs")) {
        SCOPED_TRACE(f.string());
        RenderGraph g = loadGraph(f);
        CompileOptions o;
        o.width = o.height = 8;
        compileGraph(g, device, o);
        EXPECT_EQ(graphToText(g), readTextFile(f));
    }
}

TEST(GraphFile, HistoryEdgesRoundTripExactly) {
    RenderGraph g("feedback");
    g.addPass("Temporal", "Probe", {});
    g.addPass("Spatial", "Probe", {});
    g.addEdge("Temporal.reservoirs", "Spatial.reservoirs");
    g.addEdge("Spatial.reservoirs", "Temporal.prevReservoirs", true);
    g.markOutput("Spatial.reservoirs");
    const std::string text = graphToText(g);
    EXPECT_NE(text.find("\"history\": true"), std::string::npos) << text;
    fs::path p = test::tempDir("graphfile_history") / "feedback.json";
    writeTextFile(p, text);
    RenderGraph loaded = loadGraph(p);
    ASSERT_EQ(loaded.edges().size(), 2u);
    EXPECT_FALSE(loaded.edges()[0].history);
    EXPECT_TRUE(loaded.edges()[1].history);
    EXPECT_EQ(loaded.edges()[1].from(), "Spatial.reservoirs");
    EXPECT_EQ(loaded.edges()[1].to(), "Temporal.prevReservoirs");
    EXPECT_EQ(graphToText(loaded), text) << "save(load(file)) differs from the file";
    // Only history edges carry the key: a plain edge is still {from, to}.
    auto j = nlohmann::json::parse(text);
    EXPECT_FALSE(j["edges"][0].contains("history"));
    // Removing it by its ends, then adding it back as a plain edge, is a different graph.
    loaded.removeEdge("Spatial.reservoirs", "Temporal.prevReservoirs");
    loaded.addEdge("Spatial.reservoirs", "Temporal.prevReservoirs");
    EXPECT_NE(graphToText(loaded), text);
}

TEST(GraphFile, ErrorsNameTheFileAndTheKey) {
    auto contains = [](const std::string& s, const char* part) {
        EXPECT_NE(s.find(part), std::string::npos) << "'" << part << "' not in: " << s;
    };
    std::string e = loadError(R"({"name": "x", "passes": [], "colour": 1})");
    contains(e, "bad.json");
    contains(e, "colour: unknown key");
    e = loadError(R"({"name": "x", "passes": [{"name": "A", "type": "Blur", "propertes": {}}]})");
    contains(e, "passes[0].propertes: unknown key");
    e = loadError(R"({"name": 3, "passes": []})");
    contains(e, "name: expected a string");
    e = loadError(R"({"name": "x"})");
    contains(e, "passes: missing");
    e = loadError(R"({"name": "x", "passes": [], "edges": [{"from": "A.out"}]})");
    contains(e, "edges[0].to: missing");
    e = loadError(R"({"name": "x", "passes": [], "edges": [{"from": "A.out", "to": "B.in", "history": "yes"}]})");
    contains(e, "edges[0].history: expected");
    e = loadError(R"({"name": "x", "passes": [], "edges": [{"from": "A", "to": "B", "history": true}]})");
    contains(e, "history edge 'A' -> 'B' must join two fields");
    e = loadError(R"({"name": "x", "passes": [], "outputs": [7]})");
    contains(e, "outputs[0]");
    e = loadError(R"({"name": "x", "passes": [)");
    contains(e, "invalid JSON");
    e = loadError(R"({"name": "x", "passes": [{"name": "P", "type": "PathTracer", "properties": {"spp": 1e400}}]})");
    contains(e, "passes[0].properties.spp: the number '1e400' is out of range");
    try {
        loadGraph("/nonexistent/graph.json");
        ADD_FAILURE();
    } catch (const Error& err) {
        contains(err.what(), "/nonexistent/graph.json");
        contains(err.what(), "not found");
    }
}

TEST(GraphFile, BadPropertyTypeNamesThePassAndProperty) {
    passes::registerBuiltinPasses();
    fs::path p = test::tempDir("graphprop") / "prop.json";
    writeTextFile(p, R"({"name": "x", "passes": [{"name": "B", "type": "Blur", "properties": {"radius": "two"}}],
                        "edges": [], "outputs": ["B.output"]})");
    RenderGraph g = loadGraph(p);
    CompileOptions o;
    try {
        compileGraph(g, test::gpuDevice(), o);
        ADD_FAILURE();
    } catch (const Error& e) {
        std::string m = e.what();
        EXPECT_NE(m.find("prop.json"), std::string::npos) << m;
        EXPECT_NE(m.find("pass 'B'"), std::string::npos) << m;
        EXPECT_NE(m.find("'radius': expected a non-negative integer, got \"two\""), std::string::npos) << m;
    }
}
