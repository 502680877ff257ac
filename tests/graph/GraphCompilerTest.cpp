#include <gtest/gtest.h>

#include "GraphTestUtil.h"
#include "graph/GraphRunner.h"

using namespace ghost;
using namespace ghost::graph;
using ghost::test::expectContains;
using ghost::test::probe;

namespace {

class Graph : public test::GraphTest {};

}  // namespace

TEST_F(Graph, OrdersByDependencyAndKeepsDeclarationOrderOtherwise) {
    RenderGraph g("order");
    g.addPass("C", "Probe", probe({"in"}, {"out"}));
    g.addPass("B", "Probe", probe({"in"}, {"out"}));
    g.addPass("A", "Probe", probe({}, {"out"}));
    g.addPass("X", "Probe", probe({}, {"out"}));  // independent, declared after A
    g.addPass("D", "Probe", probe({"a", "b"}, {"out"}));
    g.addEdge("A.out", "B.in");
    g.addEdge("B.out", "C.in");
    g.addEdge("C.out", "D.a");
    g.addEdge("X.out", "D.b");
    g.markOutput("D.out");
    auto plan = compile(g);
    EXPECT_EQ(order(*plan), (std::vector<std::string>{"A", "B", "C", "X", "D"}));
}

TEST_F(Graph, ExecutionOrderEdgesOrderPassesWithoutResources) {
    RenderGraph g("exec");
    g.addPass("Late", "Probe", probe({}, {"out"}));
    g.addPass("Early", "Probe", probe({}, {"out"}));
    g.addPass("Sink", "Probe", probe({"a", "b"}, {"out"}));
    g.addEdge("Late.out", "Sink.a");
    g.addEdge("Early.out", "Sink.b");
    g.addEdge("Early", "Late");
    g.markOutput("Sink.out");
    auto plan = compile(g);
    EXPECT_EQ(order(*plan), (std::vector<std::string>{"Early", "Late", "Sink"}));
}

TEST_F(Graph, CullsPassesNoOutputNeedsButKeepsSideEffects) {
    RenderGraph g("cull");
    g.addPass("Src", "Probe", probe({}, {"out"}));
    g.addPass("Used", "Probe", probe({"in"}, {"out"}));
    g.addPass("Unused", "Probe", probe({"in"}, {"out"}));
    Properties side = probe({"in"}, {});
    side.set("sideEffects", true);
    g.addPass("Writer", "Probe", side);
    g.addEdge("Src.out", "Used.in");
    g.addEdge("Src.out", "Unused.in");
    g.addEdge("Src.out", "Writer.in");
    g.markOutput("Used.out");
    auto plan = compile(g);
    EXPECT_EQ(order(*plan), (std::vector<std::string>{"Src", "Used", "Writer"}));
    EXPECT_EQ(plan->culledPasses(), (std::vector<std::string>{"Unused"}));
    // A culled pass may have unconnected required inputs: it never runs.
    g.removeEdge("Src.out", "Unused.in");
    EXPECT_NO_THROW(compile(g));
}

TEST_F(Graph, SharesResourcesAlongEdgesAndPlansBarriers) {
    RenderGraph g("share");
    g.addPass("A", "Probe", probe({}, {"out"}));
    g.addPass("B", "Probe", probe({"in"}, {"out"}));
    g.addPass("C", "Probe", probe({"x", "y"}, {"out"}));
    g.addEdge("A.out", "B.in");
    g.addEdge("A.out", "C.x");
    g.addEdge("B.out", "C.y");
    g.markOutput("C.out");
    auto plan = compile(g);
    ASSERT_EQ(plan->resources().size(), 3u);  // A.out, B.out, C.out
    const auto& c = plan->passes()[2];
    ASSERT_EQ(c.bindings.size(), 3u);
    EXPECT_EQ(plan->resources()[c.bindings[0].resource].name, "A.out");
    EXPECT_EQ(plan->resources()[c.bindings[1].resource].name, "B.out");
    // C reads A.out (written by pass 0) and B.out (written by pass 1): two read-after-write hazards.
    ASSERT_EQ(c.hazards.size(), 2u);
    EXPECT_EQ(c.hazards[0].kind, HazardKind::ReadAfterWrite);
    EXPECT_EQ(c.hazards[0].earlierPass, 0u);
    EXPECT_EQ(c.hazards[1].earlierPass, 1u);
    // Lifetimes: A.out is used by passes 0..2; the marked output lives to the end.
    EXPECT_EQ(plan->resources()[c.bindings[0].resource].lastUse, 2u);
    EXPECT_EQ(plan->resources()[c.bindings[2].resource].lastUse, plan->passes().size());
    // Timer slots are one per pass.
    for (size_t i = 0; i < plan->passes().size(); ++i) EXPECT_EQ(plan->passes()[i].timerScope, i);
}

TEST_F(Graph, UnknownPassTypeListsTheKnownOnes) {
    RenderGraph g("bad");
    g.addPass("P", "PathTrcer", {});
    g.markOutput("P.out");
    expectContains(compileError(g), {"pass 'P'", "unknown pass type 'PathTrcer'", "HistoryProbe", "Probe"});
}

TEST_F(Graph, UnknownFieldListsThePassFields) {
    RenderGraph g("bad");
    g.addPass("A", "Probe", probe({}, {"out"}));
    g.addPass("B", "Probe", probe({"in"}, {"out"}));
    g.addEdge("A.outt", "B.in");
    g.markOutput("B.out");
    expectContains(compileError(g), {"pass 'A'", "no field 'outt'", "out (output)"});
}

TEST_F(Graph, EdgeToAMissingPassListsThePasses) {
    RenderGraph g("bad");
    g.addPass("A", "Probe", probe({}, {"out"}));
    g.addEdge("A.out", "Nope.in");
    g.markOutput("A.out");
    expectContains(compileError(g), {"no pass 'Nope'", "passes: A"});
}

TEST_F(Graph, KindAndFormatMismatchesNameBothEnds) {
    RenderGraph g("bad");
    g.addPass("A", "Probe", probe({}, {"out"}, "r32f"));
    g.addPass("B", "Probe", probe({"in"}, {"out"}, "rgba32f"));
    g.addEdge("A.out", "B.in");
    g.markOutput("B.out");
    expectContains(compileError(g), {"format mismatch", "'A.out' is r32f", "'B.in' expects rgba32f"});

    RenderGraph k("bad");
    Properties buf = probe({}, {"out"});
    buf.set("kind", "buffer");
    k.addPass("A", "Probe", buf);
    k.addPass("B", "Probe", probe({"in"}, {"out"}));
    k.addEdge("A.out", "B.in");
    k.markOutput("B.out");
    expectContains(compileError(k), {"kind mismatch", "'A.out' is a buffer", "expects a texture2D"});
}

TEST_F(Graph, RequiredInputNotConnected) {
    RenderGraph g("bad");
    g.addPass("B", "Probe", probe({"in", "maybe?"}, {"out"}));
    g.markOutput("B.out");
    expectContains(compileError(g), {"pass 'B'", "required input 'in'", "not connected"});
    // The optional one alone is fine.
    RenderGraph ok("ok");
    ok.addPass("B", "Probe", probe({"maybe?"}, {"out"}));
    ok.markOutput("B.out");
    EXPECT_NO_THROW(compile(ok));
}

TEST_F(Graph, TwoEdgesIntoOneInput) {
    RenderGraph g("bad");
    g.addPass("A", "Probe", probe({}, {"out"}));
    g.addPass("A2", "Probe", probe({}, {"out"}));
    g.addPass("B", "Probe", probe({"in"}, {"out"}));
    g.addEdge("A.out", "B.in");
    g.addEdge("A2.out", "B.in");
    g.markOutput("B.out");
    expectContains(compileError(g), {"'B.in' has two edges", "'A.out'", "'A2.out'"});
}

TEST_F(Graph, CycleIsPrinted) {
    RenderGraph g("bad");
    g.addPass("A", "Probe", probe({"in?"}, {"out"}));
    g.addPass("B", "Probe", probe({"in"}, {"out"}));
    g.addPass("C", "Probe", probe({"in"}, {"out"}));
    g.addEdge("A.out", "B.in");
    g.addEdge("B.out", "C.in");
    g.addEdge("C.out", "A.in");
    g.markOutput("C.out");
    expectContains(compileError(g), {"cycle", "A -> B -> C -> A"});
}

TEST_F(Graph, MarkedOutputThatDoesNotExist) {
    RenderGraph g("bad");
    g.addPass("A", "Probe", probe({}, {"out"}));
    g.markOutput("A.color");
    expectContains(compileError(g), {"marked output 'A.color'", "no field 'color'", "out (output)"});
    RenderGraph h("bad");
    h.addPass("A", "Probe", probe({}, {"out"}));
    h.markOutput("Z.out");
    expectContains(compileError(h), {"no pass 'Z'"});
}

TEST_F(Graph, EdgeFromAnInputIsAnError) {
    RenderGraph g("bad");
    g.addPass("A", "Probe", probe({"in?"}, {"out"}));
    g.addPass("B", "Probe", probe({"in"}, {"out"}));
    g.addEdge("A.in", "B.in");
    g.markOutput("B.out");
    expectContains(compileError(g), {"'A.in' is an input", "must start at an output"});
}

TEST_F(Graph, UnknownPropertyIsAnError) {
    RenderGraph g("bad");
    Properties p = probe({}, {"out"});
    p.set("fromat", "r32f");
    g.addPass("A", "Probe", p);
    g.markOutput("A.out");
    expectContains(compileError(g), {"pass 'A'", "unknown property 'fromat'", "format"});
}

TEST_F(Graph, StructuralChangesMakeThePlanStale) {
    RenderGraph g("v");
    g.addPass("A", "Probe", probe({}, {"out"}));
    g.markOutput("A.out");
    auto plan = compile(g);
    EXPECT_EQ(plan->graphVersion(), g.version());
    g.addPass("B", "Probe", probe({"in"}, {"out"}));
    EXPECT_NE(plan->graphVersion(), g.version());
    g.removePass("B");
    EXPECT_THROW(g.removePass("B"), Error);
    EXPECT_THROW(g.addPass("A", "Probe", {}), Error);  // duplicate name
    EXPECT_THROW(g.addEdge("A.out", "B"), Error);      // field to pass
    EXPECT_THROW(g.markOutput("A"), Error);            // not Pass.field
}

TEST_F(Graph, HistoryIsSwappedEachFrameAndInvalidatedOnResetAndResize) {
    RenderGraph g("history");
    g.addPass("H", "HistoryProbe", {});
    g.markOutput("H.output");
    test::registerTestPasses(PassRegistry::global());  // GraphRunner compiles against the global registry
    GraphRunner runner(device, g);
    runner.setResolution(4, 3);
    auto plan = &runner.compile();
    const auto& res = plan->resources();
    auto it = std::find_if(res.begin(), res.end(), [](const PlannedResource& r) { return r.name == "H.count"; });
    ASSERT_NE(it, res.end());
    EXPECT_TRUE(it->history);
    ASSERT_TRUE(it->textures[1]) << "a history field gets a pair";
    auto value = [&] { return runner.readOutput("H.output").pixel(3, 2)[0]; };
    for (int f = 0; f < 5; ++f) runner.renderFrame();
    EXPECT_EQ(value(), 4.f) << "frames 0..4: the first sees invalid history, each later one adds one";
    runner.resetHistory();
    runner.renderFrame();
    EXPECT_EQ(value(), 0.f) << "after an explicit reset";
    runner.renderFrame();
    EXPECT_EQ(value(), 1.f);
    runner.setResolution(5, 3);
    runner.renderFrame();
    EXPECT_EQ(runner.readOutput("H.output").pixel(4, 2)[0], 0.f) << "after a resize";
}
