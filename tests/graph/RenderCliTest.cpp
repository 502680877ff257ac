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
}

TEST(GhostRender, ListsPassTypes) {
    auto r = run("--list-passes");
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("TestPattern"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("Blur"), std::string::npos) << r.output;
}
