// End-to-end: the ghost-render program, as a user runs it.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "GpuTestEnv.h"
#include "RunProgram.h"
#include "core/File.h"
#include "core/Image.h"

using namespace ghost;
namespace fs = std::filesystem;

namespace {

test::ProgramResult run(const std::string& args) { return test::runProgram(GHOST_RENDER_BIN, args); }

std::string graphPath(const char* name) { return std::string(GHOST_SOURCE_DIR) + "/graphs/" + name; }

}  // namespace

TEST(GhostRender, RendersAGraphEndToEnd) {
    fs::path out = test::tempDir("render_e2e");
    auto r = run("--graph " + graphPath("test_pattern.json") + " --frames 6 --res 48x32 --validation --out " +
                 out.string() + " --profile " + (out / "profile.json").string() + " --trace " +
                 (out / "trace.json").string());
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("frame 6/6"), std::string::npos) << r.output;
    for (const char* f : {"Blur.output.exr", "Pattern.output.exr", "Blur.output.png", "profile.json", "trace.json"})
        EXPECT_TRUE(fs::exists(out / f)) << f << "\n" << r.output;
    Image img = readExr(out / "Blur.output.exr");
    EXPECT_EQ(img.width, 48u);
    EXPECT_EQ(img.height, 32u);
    auto profile = nlohmann::json::parse(readTextFile(out / "profile.json"));
    EXPECT_EQ(profile["frame_count"], 4);  // 6 frames, 2 warm-up
    EXPECT_TRUE(profile["events"].contains("/frame/test_pattern/Pattern/gpu_time"));
    EXPECT_TRUE(profile["events"].contains("/frame/test_pattern/Blur/gpu_time"));
    EXPECT_FALSE(profile["metadata"]["device"].get<std::string>().empty());
    auto trace = nlohmann::json::parse(readTextFile(out / "trace.json"));
    EXPECT_TRUE(trace["traceEvents"].is_array());
}

TEST(GhostRender, SameSeedGivesIdenticalImages) {
    fs::path a = test::tempDir("render_seed_a"), b = test::tempDir("render_seed_b");
    ASSERT_EQ(run("--graph " + graphPath("test_pattern.json") + " --frames 3 --res 32x32 --seed 5 --out " + a.string()).code, 0);
    ASSERT_EQ(run("--graph " + graphPath("test_pattern.json") + " --frames 3 --res 32x32 --seed 5 --out " + b.string()).code, 0);
    Image ia = readExr(a / "Blur.output.exr"), ib = readExr(b / "Blur.output.exr");
    ASSERT_EQ(ia.rgba.size(), ib.rgba.size());
    EXPECT_EQ(0, std::memcmp(ia.rgba.data(), ib.rgba.data(), ia.rgba.size() * 4));
}

TEST(GhostRender, BadInputFailsWithAMessage) {
    fs::path dir = test::tempDir("render_bad");
    writeTextFile(dir / "cycle.json", R"({"name": "cyc", "passes": [
        {"name": "A", "type": "Blur", "properties": {}}, {"name": "B", "type": "Blur", "properties": {}}],
        "edges": [{"from": "A.output", "to": "B.input"}, {"from": "B.output", "to": "A.input"}],
        "outputs": ["B.output"]})");
    auto r = run("--graph " + (dir / "cycle.json").string() + " --out " + dir.string());
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.output.find("cycle"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("A -> B -> A"), std::string::npos) << r.output;

    writeTextFile(dir / "dangling.json", R"({"name": "d", "passes": [{"name": "B", "type": "Blur", "properties": {}}],
        "edges": [], "outputs": ["B.output"]})");
    r = run("--graph " + (dir / "dangling.json").string() + " --out " + dir.string());
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.output.find("required input 'input'"), std::string::npos) << r.output;

    r = run("--graph " + graphPath("test_pattern.json") + " --res 64");
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.output.find("--res"), std::string::npos) << r.output;
    r = run("--frobnicate");
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.output.find("unknown option '--frobnicate'"), std::string::npos) << r.output;
    r = run("--graph /nonexistent.json");
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.output.find("/nonexistent.json"), std::string::npos) << r.output;
    // An --out that is a file is refused before rendering.
    writeTextFile(dir / "a_file", "x");
    r = run("--graph " + graphPath("test_pattern.json") + " --out " + (dir / "a_file").string());
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.output.find("option --out: '" + (dir / "a_file").string() + "' is a file"), std::string::npos) << r.output;
    // --spp 0 is refused as "spp": 0 in a graph file is (it rendered 1 spp before).
    r = run("--graph " + graphPath("test_pattern.json") + " --spp 0 --out " + dir.string());
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.output.find("option --spp: expected a positive number"), std::string::npos) << r.output;
    // --frames -1 and 0 are refused alike (-1 read "expected a non-negative integer", though 0 is refused too).
    for (const char* frames : {"-1", "0"}) {
        r = run("--graph " + graphPath("test_pattern.json") + " --frames " + frames + " --out " + dir.string());
        EXPECT_NE(r.code, 0);
        EXPECT_NE(r.output.find(std::string("option --frames: expected a positive integer, got '") + frames + "'"),
                  std::string::npos) << r.output;
    }
}

TEST(GhostRender, ListsPassTypes) {
    auto r = run("--list-passes");
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("TestPattern"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("Blur"), std::string::npos) << r.output;
}

TEST(GhostRender, ListsThePropertiesOfEachPassFromItsDeclarations) {
    auto r = run("--list-passes --properties --format markdown");
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("### `Blur`"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("| `radius` | uint | `2` | at most 32 | half window size in pixels"), std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("| `shift` | string | `\"hybrid\"` | hybrid, replay, reconnection |"), std::string::npos)
        << r.output;
    for (const char* bad :
         {"--properties", "--list-passes --format markdown", "--list-passes --properties --format xml"}) {
        r = run(bad);
        EXPECT_NE(r.code, 0) << bad;
        EXPECT_NE(r.output.find("option --"), std::string::npos) << bad << ": " << r.output;
    }
    EXPECT_NE(run("--list-passes --properties --format xml").output.find("expected text or markdown, got 'xml'"),
              std::string::npos);
}

TEST(GhostRender, SetOverridesPassProperties) {
    fs::path out = test::tempDir("render_set");
    // Brightness 0 makes the pattern black, and so its blur; a bare word and JSON both parse.
    auto r = run("--graph " + graphPath("test_pattern.json") + " --frames 1 --res 16x16 --set Pattern.brightness=0 " +
                 "--set Blur.radius=1 --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.output;
    Image black = readExr(out / "Blur.output.exr");
    for (size_t i = 0; i < black.rgba.size(); i += 4) ASSERT_EQ(black.rgba[i], 0.f) << "pixel " << i / 4;
    r = run("--graph " + graphPath("test_pattern.json") + " --frames 1 --res 16x16 --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_GT(readExr(out / "Blur.output.exr").pixel(3, 3)[0], 0.f) << "the default pattern is not black";
}

TEST(GhostRender, BadSetNamesThePassAndTheProperty) {
    const std::string base = "--graph " + graphPath("test_pattern.json") + " --frames 1 --res 8x8 --out " +
                             test::tempDir("render_badset").string() + " ";
    auto r = run(base + "--set Nope.radius=1");
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.output.find("--set Nope.radius=1"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("no pass 'Nope' (passes: Pattern, Blur)"), std::string::npos) << r.output;
    r = run(base + "--set Blur.radus=1");
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.output.find("pass 'Blur' (Blur): unknown property 'radus' (properties: radius, sigma)"),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("set on the command line: --set Blur.radus=1"), std::string::npos) << r.output;
    r = run(base + "--set Blur.radius=99");
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.output.find("pass 'Blur' (Blur): property 'radius': expected at most 32, got 99"), std::string::npos)
        << r.output;
    r = run(base + "--set Blur.sigma=wide");
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.output.find("property 'sigma': expected a number, got \"wide\""), std::string::npos) << r.output;
    r = run(base + "--set Blur.radius");
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.output.find("PASS.PROPERTY=VALUE"), std::string::npos) << r.output;
}

TEST(GhostRender, DumpPlanShowsHistoryEdges) {
    // ErrorMeasure against the previous frame of the pattern: a history edge between builtin passes.
    fs::path dir = test::tempDir("render_history");
    writeTextFile(dir / "history.json", R"({"name": "hist", "passes": [
        {"name": "Pattern", "type": "TestPattern", "properties": {}}, {"name": "Error", "type": "ErrorMeasure", "properties": {}}],
        "edges": [{"from": "Pattern.output", "to": "Error.input"},
                  {"from": "Pattern.output", "to": "Error.reference", "history": true}],
        "outputs": ["Error.error"]})");
    auto r = run("--graph " + (dir / "history.json").string() + " --frames 3 --res 16x16 --dump-plan --out " +
                 dir.string());
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("history edge Pattern.output -> Error.reference (last frame's copy)"), std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("reference r -> Pattern.output (last frame's copy)"), std::string::npos) << r.output;
    // The moving disc differs from the previous frame, so the error against it is not zero.
    EXPECT_NE(r.output.find("Error.mape = "), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("Error.mape = 0\n"), std::string::npos) << r.output;
}

TEST(GhostRender, AnimatedSceneKeepsHistoryUntilASequenceLoops) {
    // fog_animated: a camera dolly and an 8-frame fog sequence at 24 fps that loops. Motion keeps history (the
    // accumulation goes on); the loop back to frame 0 at frame 8 is a cut.
    fs::path dir = test::tempDir("render_animated");
    writeTextFile(dir / "acc.json", R"({"name": "acc", "passes": [
        {"name": "Debug", "type": "SceneDebug", "properties": {"steps": 4}},
        {"name": "Acc", "type": "Accumulate", "properties": {}}],
        "edges": [{"from": "Debug.color", "to": "Acc.input"}], "outputs": ["Acc.output"]})");
    const std::string base = "--scene " + std::string(GHOST_SOURCE_DIR) + "/scenes/fog_animated.json --graph " +
                             (dir / "acc.json").string() + " --res 16x16 --fps 24 --out " + dir.string();
    auto r = run(base + " --frames 8");
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("Acc.frames = 8\n"), std::string::npos) << r.output;
    r = run(base + " --frames 11");
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("Acc.frames = 3\n"), std::string::npos) << "frames 8, 9, 10 after the loop\n" << r.output;
}

TEST(GhostRender, OutOfDeviceMemoryNamesThePassTheResourceAndTheSize) {
    // 16384x16384 RGBA32F is 4 GiB per texture. Under an 8 GiB address-space limit (the shell's ulimit -v, so the
    // test does not depend on how much memory the machine has) lavapipe's allocation fails; the message used to
    // be "Vulkan call failed: vkBindImageMemory(...) returned VK_ERROR_OUT_OF_DEVICE_MEMORY".
    fs::path dir = test::tempDir("render_oom");
    auto r = test::runProgram("ulimit -v 8000000; " + std::string(GHOST_RENDER_BIN),
                              "--graph " + graphPath("null_scattering.json") + " --scene " + std::string(GHOST_SOURCE_DIR) +
                                  "/scenes/default.json --res 16384x16384 --out " + dir.string());
    ASSERT_EQ(r.code, 1) << r.output;
    EXPECT_NE(r.output.find("ghost-render: graph '" + graphPath("null_scattering.json") + "': pass '"),
              std::string::npos) << r.output;
    EXPECT_NE(r.output.find("cannot allocate its output '"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(" MiB this graph's "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(" resources need at 16384x16384)"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("bytes (4096 MiB) of device memory for a 16384x16384x1 rgba32f image"), std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("try a smaller --res"), std::string::npos) << r.output;
}

TEST(GhostRender, PathsCutShortByALimitAreAWarning) {
    // The default scene's fog blob at densityScale 1e5 (was 8): on lavapipe a quarter of the paths through it take
    // more tentative collisions than the driver's loop limit lets one path run, and end early. The image was then
    // too dark with nothing said but a metric; now each pass whose paths were cut short gets a warning line.
    fs::path dir = test::tempDir("render_dense");
    std::string text = readTextFile(fs::path(GHOST_SOURCE_DIR) / "scenes/default.json");
    const std::string from = "\"densityScale\": 8.0";
    ASSERT_NE(text.find(from), std::string::npos);
    text.replace(text.find(from), from.size(), "\"densityScale\": 1e5");
    writeTextFile(dir / "dense.json", text);
    auto r = run("--graph " + graphPath("null_scattering.json") + " --scene " + (dir / "dense.json").string() +
                 " --res 16x16 --spp 1 --out " + dir.string());
    ASSERT_EQ(r.code, 0) << r.output;
    const std::string key = "PathTracer.truncatedPaths = ";
    const size_t at = r.output.find(key);
    ASSERT_NE(at, std::string::npos) << r.output;
    const double truncated = std::stod(r.output.substr(at + key.size()));
    if (r.output.find("llvmpipe") != std::string::npos) {
        EXPECT_GT(truncated, 0.0) << "lavapipe's loop limit cuts paths through this medium\n" << r.output;
    }
    if (truncated > 0) {
        EXPECT_NE(r.output.find("ghost-render: warning: PathTracer: "), std::string::npos) << r.output;
        EXPECT_NE(r.output.find("paths ("), std::string::npos) << r.output;
        EXPECT_NE(r.output.find("were cut short by the driver's loop limit"), std::string::npos) << r.output;
        EXPECT_NE(r.output.find("the image is biased"), std::string::npos) << r.output;
    } else {
        EXPECT_EQ(r.output.find("warning: PathTracer"), std::string::npos) << r.output;
    }
}
