// Hot reload: rebuilding passes recompiles edited kernels; a kernel that fails to compile leaves the last good
// program running and reports file and line.
#include <gtest/gtest.h>

#include "GpuTestEnv.h"
#include "TestPasses.h"
#include "core/File.h"
#include "graph/GraphCompiler.h"
#include "graph/GraphRunner.h"

using namespace ghost;
using namespace ghost::graph;

namespace {

std::string kernel(float value) {
    return "#version 460\n"
           "layout(local_size_x = 8, local_size_y = 8) in;\n"
           "layout(binding = 0, rgba32f) uniform writeonly image2D gOutput;\n"
           "void main() { imageStore(gOutput, ivec2(gl_GlobalInvocationID.xy), vec4(" +
           std::to_string(value) + ")); }\n";
}

class HotReload : public test::GpuTest {};

}  // namespace

TEST_F(HotReload, EditedKernelIsPickedUpAndABrokenOneKeepsTheLastGoodProgram) {
    test::registerTestPasses(PassRegistry::global());
    auto dir = test::tempDir("hot_reload");
    const auto file = dir / "Probe.comp";
    writeTextFile(file, kernel(1.f));
    RenderGraph g("reload");
    Properties p;
    p.set("kernel", file.string());
    g.addPass("K", "KernelProbe", p);
    g.markOutput("K.output");
    GraphRunner runner(device, g);
    runner.setResolution(8, 8);
    runner.renderFrame();
    EXPECT_EQ(runner.readOutput("K.output").pixel(3, 3)[0], 1.f);

    // An edit: the reload recompiles and the next frame shows it.
    writeTextFile(file, kernel(2.f));
    device->waitIdle();
    EXPECT_EQ(reloadPasses(g, device), "");
    runner.renderFrame();
    EXPECT_EQ(runner.readOutput("K.output").pixel(3, 3)[0], 2.f);

    // A broken edit (line 4): the error names the pass, the file and the line; the old program keeps running.
    writeTextFile(file, "#version 460\nlayout(local_size_x = 8, local_size_y = 8) in;\n"
                        "layout(binding = 0, rgba32f) uniform writeonly image2D gOutput;\n"
                        "void main() { imageStore(gOutput, ivec2(0), vec4(undefinedName)); }\n");
    device->waitIdle();
    std::string error = reloadPasses(g, device);
    EXPECT_NE(error.find("pass 'K'"), std::string::npos) << error;
    EXPECT_NE(error.find("Probe.comp:4:"), std::string::npos) << error;
    EXPECT_NE(error.find("undefinedName"), std::string::npos) << error;
    runner.renderFrame();
    EXPECT_EQ(runner.readOutput("K.output").pixel(3, 3)[0], 2.f) << "the last good program stopped running";

    // Fixed again.
    writeTextFile(file, kernel(3.f));
    device->waitIdle();
    EXPECT_EQ(reloadPasses(g, device), "");
    runner.renderFrame();
    EXPECT_EQ(runner.readOutput("K.output").pixel(3, 3)[0], 3.f);
}
