// History edges: an input reads what a (possibly later) pass's output held at the end of the previous frame. A
// two-pass feedback loop (HistoryRead -> Ema, and Ema -> HistoryRead through a history edge) must give the closed
// form of an exponential moving average; validity, zeroing, ordering, cycles, culling and validation are checked
// on small graphs.
#include <gtest/gtest.h>

#include <cmath>

#include "GraphTestUtil.h"
#include "graph/GraphRunner.h"

using namespace ghost;
using namespace ghost::graph;
using ghost::test::expectContains;
using ghost::test::probe;

namespace {

constexpr float kAlpha = 0.25f;

// A (HistoryRead) reads B's last "ema" through a history edge and feeds it to B (Ema), which runs after A.
RenderGraph feedbackGraph() {
    RenderGraph g("feedback");
    g.addPass("B", "Ema", {});  // declared first: the order must still put A first
    g.addPass("A", "HistoryRead", {});
    g.addEdge("A.out", "B.in");
    g.addEdge("B.ema", "A.prev", true);
    g.markOutput("B.ema");
    g.markOutput("A.out");
    return g;
}

class HistoryEdge : public test::GraphTest {
protected:
    void SetUp() override {
        GraphTest::SetUp();
        test::registerTestPasses(PassRegistry::global());  // GraphRunner compiles against the global registry
    }
};

}  // namespace

TEST_F(HistoryEdge, FeedbackLoopGivesTheClosedFormOfTheMovingAverage) {
    RenderGraph g = feedbackGraph();
    GraphRunner runner(device, g);
    runner.setResolution(3, 2);
    EXPECT_EQ(order(runner.compile()), (std::vector<std::string>{"A", "B"}));
    // ema_N = (1 - a) ema_{N-1} + a with ema_0 = 0 (invalid history on frame 0): 1 - (1 - a)^N after N frames. With
    // a = 1/4 every step is exact in float up to N = 11, so the GPU must match to the last ulp or so.
    for (int n = 1; n <= 8; ++n) {
        runner.renderFrame();
        const float expected = 1.f - std::pow(1.f - kAlpha, float(n));
        EXPECT_FLOAT_EQ(runner.readOutput("B.ema").pixel(2, 1)[0], expected) << "after " << n << " frames";
        const float* a = runner.readOutput("A.out").pixel(0, 1);
        EXPECT_EQ(a[1], n == 1 ? 0.f : 1.f) << "historyValid on frame " << n - 1;
        EXPECT_FLOAT_EQ(a[2], n == 1 ? 0.f : 1.f - std::pow(1.f - kAlpha, float(n - 1))) << "last frame's ema";
    }
}

TEST_F(HistoryEdge, InvalidAfterResetAndResizeWithTheInputZeroed) {
    RenderGraph g = feedbackGraph();
    GraphRunner runner(device, g);
    runner.setResolution(3, 2);
    for (int f = 0; f < 4; ++f) runner.renderFrame();
    ASSERT_GT(runner.readOutput("B.ema").pixel(0, 0)[0], 0.6f);
    // After a reset the input is still bound, and reads zeros rather than the frame before the cut.
    runner.resetHistory();
    runner.renderFrame();
    const float* a = runner.readOutput("A.out").pixel(1, 1);
    EXPECT_EQ(a[1], 0.f) << "historyValid after a reset";
    EXPECT_EQ(a[2], 0.f) << "last frame's copy must read as zero after a reset";
    EXPECT_FLOAT_EQ(runner.readOutput("B.ema").pixel(1, 1)[0], kAlpha);
    runner.renderFrame();
    EXPECT_EQ(runner.readOutput("A.out").pixel(1, 1)[1], 1.f);
    EXPECT_FLOAT_EQ(runner.readOutput("B.ema").pixel(1, 1)[0], 1.f - (1.f - kAlpha) * (1.f - kAlpha));
    // A resize recompiles: history starts over.
    runner.setResolution(5, 3);
    runner.renderFrame();
    EXPECT_EQ(runner.readOutput("A.out").pixel(4, 2)[1], 0.f) << "historyValid after a resize";
    EXPECT_FLOAT_EQ(runner.readOutput("B.ema").pixel(4, 2)[0], kAlpha);
}

TEST_F(HistoryEdge, SourceBecomesAPersistentPairAndThePlanSaysSo) {
    RenderGraph g = feedbackGraph();
    auto plan = compile(g);
    const auto& res = plan->resources();
    auto it = std::find_if(res.begin(), res.end(), [](const PlannedResource& r) { return r.name == "B.ema"; });
    ASSERT_NE(it, res.end());
    EXPECT_TRUE(it->history);
    EXPECT_TRUE(it->persistent) << "history copies must never be aliased";
    ASSERT_TRUE(it->textures[0] && it->textures[1]);
    EXPECT_NE(it->textures[0], it->textures[1]);
    const PlannedPass& a = plan->passes()[0];
    ASSERT_EQ(a.name, "A");
    auto prev =
        std::find_if(a.bindings.begin(), a.bindings.end(), [](const FieldBinding& b) { return b.field == "prev"; });
    ASSERT_NE(prev, a.bindings.end());
    EXPECT_TRUE(prev->previousFrame);
    EXPECT_EQ(&res[prev->resource], &*it);
    EXPECT_TRUE(a.hazards.empty()) << "last frame's copy is not written this frame: no barrier inside the frame";
    ASSERT_EQ(plan->historyEdges().size(), 1u);
    expectContains(plan->describe(), {"history edge B.ema -> A.prev (last frame's copy)",
                                      "prev r -> B.ema (last frame's copy)", "history pair"});
}

TEST_F(HistoryEdge, OnlyNonHistoryCyclesAreRefused) {
    RenderGraph g("cycle");
    g.addPass("P", "Probe", probe({"in"}, {"out"}));
    g.addPass("Q", "Probe", probe({"in"}, {"out"}));
    g.addEdge("P.out", "Q.in");
    g.addEdge("Q.out", "P.in");
    g.markOutput("Q.out");
    expectContains(compileError(g), {"cycle", "P -> Q -> P"});
    g.removeEdge("Q.out", "P.in");
    g.addEdge("Q.out", "P.in", true);
    auto plan = compile(g);
    EXPECT_EQ(order(*plan), (std::vector<std::string>{"P", "Q"}));
    // A third pass closing a real cycle is still refused, history edge or not.
    g.addPass("R", "Probe", probe({"in"}, {"out"}));
    g.addEdge("Q.out", "R.in");
    g.removeEdge("P.out", "Q.in");
    g.addEdge("R.out", "Q.in");
    expectContains(compileError(g), {"cycle", "Q -> R -> Q"});
}

TEST_F(HistoryEdge, ValidatedLikeOtherEdges) {
    RenderGraph f("bad");
    f.addPass("A", "HistoryRead", {});
    f.addPass("S", "Probe", probe({}, {"out"}, "r32f"));
    f.addEdge("S.out", "A.prev", true);
    f.markOutput("A.out");
    expectContains(compileError(f), {"pass 'A'", "history edge 'S.out' -> 'A.prev'", "format mismatch",
                                     "'S.out' is r32f", "'A.prev' expects rgba32f"});

    RenderGraph k("bad");
    Properties buf = probe({}, {"out"});
    buf.set("kind", "buffer");
    k.addPass("A", "HistoryRead", {});
    k.addPass("S", "Probe", buf);
    k.addEdge("S.out", "A.prev", true);
    k.markOutput("A.out");
    expectContains(compileError(k), {"history edge", "kind mismatch", "'S.out' is a buffer"});

    RenderGraph u("bad");
    u.addPass("A", "HistoryRead", {});
    u.addEdge("A.outt", "A.prev", true);
    u.markOutput("A.out");
    expectContains(compileError(u), {"pass 'A'", "history edge 'A.outt' -> 'A.prev'", "no field 'outt'"});

    RenderGraph t("bad");
    t.addPass("A", "HistoryRead", {});
    t.addPass("S", "HistoryRead", {});
    t.addEdge("S.out", "A.prev");
    t.addEdge("A.out", "A.prev", true);
    t.addEdge("A.out", "S.prev", true);
    t.markOutput("A.out");
    expectContains(compileError(t), {"'A.prev' has two edges", "'S.out'", "'A.out'"});

    EXPECT_THROW(t.addEdge("A", "S", true), Error) << "a history edge must join fields";
}

TEST_F(HistoryEdge, RunningDestinationKeepsItsSourceAlive) {
    // Only A.out is marked; B is needed only through the history edge into A, and must still run every frame.
    RenderGraph g = feedbackGraph();
    g.unmarkOutput("B.ema");
    GraphRunner runner(device, g);
    runner.setResolution(2, 2);
    EXPECT_TRUE(runner.compile().culledPasses().empty());
    for (int f = 0; f < 3; ++f) runner.renderFrame();
    EXPECT_FLOAT_EQ(runner.readOutput("A.out").pixel(1, 1)[0], 1.f - (1.f - kAlpha) * (1.f - kAlpha));

    // A history edge into a pass nothing needs keeps nothing alive.
    RenderGraph c("cull");
    c.addPass("Out", "Probe", probe({}, {"out"}));
    c.addPass("Src", "Probe", probe({}, {"out"}));
    c.addPass("Unused", "Probe", probe({"in"}, {"out"}));
    c.addEdge("Src.out", "Unused.in", true);
    c.markOutput("Out.out");
    EXPECT_EQ(compile(c)->culledPasses(), (std::vector<std::string>{"Src", "Unused"}));
}
