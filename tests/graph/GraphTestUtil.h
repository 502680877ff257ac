// GraphTestUtil: what the graph compiler tests share: Probe properties, a fixture that compiles graphs against a
// registry of the test passes (TestPasses.h), and a text check for error messages.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "GpuTestEnv.h"
#include "TestPasses.h"
#include "graph/GraphCompiler.h"

namespace ghost::test {

// Properties of a Probe pass with these fields (see TestPasses.h).
inline Properties probe(std::vector<std::string> inputs, std::vector<std::string> outputs,
                        std::string format = "rgba32f") {
    Properties p;
    p.set("inputs", inputs);
    p.set("outputs", outputs);
    p.set("format", format);
    return p;
}

inline void expectContains(const std::string& text, std::initializer_list<const char*> parts) {
    for (const char* p : parts) EXPECT_NE(text.find(p), std::string::npos) << "'" << p << "' not in: " << text;
}

class GraphTest : public GpuTest {
protected:
    void SetUp() override {
        GpuTest::SetUp();
        registerTestPasses(registry);
        probeLog().clear();
    }
    // Compiles at 8x8 against `registry`.
    std::unique_ptr<graph::ExecutionPlan> compile(graph::RenderGraph& g) {
        graph::CompileOptions o;
        o.width = 8;
        o.height = 8;
        o.registry = &registry;
        return graph::compileGraph(g, device, o);
    }
    std::string compileError(graph::RenderGraph& g) {
        try {
            compile(g);
        } catch (const Error& e) {
            return e.what();
        }
        ADD_FAILURE() << "expected a compile error";
        return "";
    }
    static std::vector<std::string> order(const graph::ExecutionPlan& plan) {
        std::vector<std::string> names;
        for (const auto& p : plan.passes()) names.push_back(p.name);
        return names;
    }
    graph::PassRegistry registry;
};

}  // namespace ghost::test
