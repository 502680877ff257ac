// SceneDebugRenderTest: end to end, as a user runs it: ghost-render --scene scenes/default.json with the
// SceneDebug graph at 32x32 and validation on gives a finite image that is not blank (sky, ground, box and fog
// differ), and scene errors end ghost-render with a message naming the file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>

#include "GpuTestEnv.h"
#include "RunProgram.h"
#include "core/File.h"
#include "core/Image.h"

using namespace ghost;
namespace fs = std::filesystem;

namespace {

test::ProgramResult run(const std::string& args) { return test::runProgram(GHOST_RENDER_BIN, args); }

std::string source(const std::string& relative) { return std::string(GHOST_SOURCE_DIR) + "/" + relative; }

}  // namespace

TEST(SceneDebugRender, DefaultSceneGivesAFiniteRecognizableImage) {
    fs::path out = test::tempDir("scenedebug_default");
    auto r = run("--scene " + source("scenes/default.json") + " --graph " + source("graphs/scene_debug.json") +
                 " --res 32x32 --frames 2 --validation --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.output;
    Image img = readExr(out / "Debug.color.exr");
    ASSERT_EQ(img.width, 32u);
    ASSERT_EQ(img.height, 32u);
    EXPECT_TRUE(fs::exists(out / "Debug.color.png"));
    double sum = 0, sum2 = 0;
    std::set<int> levels;
    int nonFinite = 0;
    for (size_t i = 0; i < img.rgba.size(); i += 4) {
        for (int c = 0; c < 3; ++c) nonFinite += !std::isfinite(img.rgba[i + c]);
        const float lum = 0.2126f * img.rgba[i] + 0.7152f * img.rgba[i + 1] + 0.0722f * img.rgba[i + 2];
        sum += lum, sum2 += lum * lum;
        levels.insert(int(lum * 64));
    }
    const double n = double(img.width) * img.height, mean = sum / n, sd = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
    EXPECT_EQ(nonFinite, 0);
    EXPECT_GT(mean, 0.05) << "image is (nearly) black";
    EXPECT_GT(sd, 0.02) << "image is flat";
    EXPECT_GE(levels.size(), 8u) << "too few distinct brightness levels for sky, ground, box and fog";
    // The sky colour (0.25, 0.35, 0.55) is in the top-left corner: blue dominates.
    const float* corner = img.rgba.data();
    EXPECT_GT(corner[2], corner[0]) << "top-left pixel should be sky blue";
}

TEST(SceneDebugRender, SceneErrorsExitNonZeroNamingTheFile) {
    fs::path dir = test::tempDir("scenedebug_bad");
    writeTextFile(dir / "bad.json", R"({"camera": {"fovY": 40}, "colour": 1})");
    auto r = run("--scene " + (dir / "bad.json").string() + " --graph " + source("graphs/scene_debug.json") +
                 " --res 8x8 --out " + dir.string());
    EXPECT_EQ(r.code, 1) << r.output;
    EXPECT_NE(r.output.find("bad.json"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("colour"), std::string::npos) << r.output;
    r = run("--scene /nonexistent/scene.json --graph " + source("graphs/scene_debug.json") + " --out " + dir.string());
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.output.find("/nonexistent/scene.json"), std::string::npos) << r.output;
    // The SceneDebug graph without a scene says what is missing.
    r = run("--graph " + source("graphs/scene_debug.json") + " --res 8x8 --out " + dir.string());
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.output.find("--scene"), std::string::npos) << r.output;
}
