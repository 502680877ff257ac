// EditorOptions: the automation flags parse into the schedule, and bad input fails with a message naming the
// option.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/Error.h"
#include "editor/EditorOptions.h"
#include "editor/EditorRenderer.h"

using namespace ghost;
using namespace ghost::editor;

namespace {

std::optional<EditorOptions> parse(std::vector<const char*> args) {
    args.insert(args.begin(), "ghost-editor");
    return parseEditorOptions(int(args.size()), args.data());
}

std::string errorOf(std::vector<const char*> args) {
    try {
        parse(std::move(args));
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(EditorOptions, Schedule) {
    auto o = parse({"--res", "320x240", "--switch-graph", "b", "--at-frame", "3", "--screenshot-at", "2:out/a.png",
                    "--screenshot-at", "4:C:/x.png", "--resize-at", "5:400x300", "--exit"});
    ASSERT_TRUE(o);
    EXPECT_EQ(o->resolution.width, 320u);
    ASSERT_EQ(o->switches.size(), 1u);
    EXPECT_EQ(o->switches[0].graph, "b");
    EXPECT_EQ(o->switches[0].frame, 3u);
    ASSERT_EQ(o->screenshots.size(), 2u);
    EXPECT_EQ(o->screenshots[0].path, "out/a.png");
    EXPECT_EQ(o->screenshots[1].path, "C:/x.png");  // only the first ':' separates the frame
    ASSERT_EQ(o->resizes.size(), 1u);
    EXPECT_EQ(o->resizes[0].size.height, 300u);
    EXPECT_EQ(o->lastFrame(), 5u);
}

TEST(EditorOptions, FramesAndFinalScreenshot) {
    auto o = parse({"--frames", "10", "--screenshot", "last.png"});
    ASSERT_TRUE(o);
    EXPECT_EQ(o->lastFrame(), 9u);
    ASSERT_EQ(o->screenshots.size(), 1u);
    EXPECT_EQ(o->screenshots[0].frame, 9u);
    EXPECT_FALSE(parse({})->lastFrame());  // interactive: runs until the window closes
}

TEST(EditorOptions, Errors) {
    EXPECT_NE(errorOf({"--switch-graph", "b"}).find("--at-frame"), std::string::npos);
    EXPECT_NE(errorOf({"--screenshot-at", "x:a.png", "--exit"}).find("--screenshot-at"), std::string::npos);
    EXPECT_NE(errorOf({"--screenshot-at", "3", "--exit"}).find("FRAME:FILE"), std::string::npos);
    EXPECT_NE(errorOf({"--screenshot", "a.png"}).find("--frames N, --exit or --render-frames N"), std::string::npos);
    EXPECT_NE(errorOf({"--frames", "3", "--screenshot-at", "5:a.png"}).find("after the last frame"), std::string::npos);
    EXPECT_NE(errorOf({"--resize-at", "1:0x5", "--exit"}).find("--resize-at"), std::string::npos);
    EXPECT_NE(errorOf({"--bogus"}).find("unknown option '--bogus'"), std::string::npos);
}

TEST(EditorOptions, SetOverridesInOrder) {
    auto o =
        parse({"--set", "PathTracer.mis=nee", "--set", "Temporal.enabled=false", "--set", "ToneMapper.exposure=-1"});
    ASSERT_TRUE(o);
    ASSERT_EQ(o->propertySets.size(), 3u);
    EXPECT_EQ(o->propertySets[0].pass, "PathTracer");
    EXPECT_EQ(o->propertySets[0].property, "mis");
    EXPECT_EQ(o->propertySets[0].value, "nee");
    EXPECT_EQ(o->propertySets[1].value, false);
    EXPECT_EQ(o->propertySets[2].value, -1);
    EXPECT_EQ(o->propertySets[2].option, "--set ToneMapper.exposure=-1");
    EXPECT_NE(errorOf({"--set", "exposure=1"}).find("option --set: expected PASS.PROPERTY=VALUE"), std::string::npos);
    EXPECT_NE(errorOf({"--set", "A.b=[1"}).find("not valid JSON"), std::string::npos);
    EXPECT_NE(errorOf({"--set"}).find("--set"), std::string::npos);
}

TEST(EditorOptions, HistoryChangeTellsMotionFromCuts) {
    FrameContext ctx;
    ctx.frameIndex = 3;
    EXPECT_EQ(historyChange(ctx), HistoryChange::None);
    ctx.cameraChanged = true;
    EXPECT_EQ(historyChange(ctx), HistoryChange::RestartAccumulation) << "an orbit keeps temporal history";
    ctx.cameraChanged = false;
    ctx.sceneChanged = true;
    EXPECT_EQ(historyChange(ctx), HistoryChange::RestartAccumulation) << "a sequence playing keeps history";
    ctx.cut = true;
    EXPECT_EQ(historyChange(ctx), HistoryChange::Reset);
    ctx.frameIndex = 0;
    EXPECT_EQ(historyChange(ctx), HistoryChange::None) << "the first frame after activate() is fresh already";
}

TEST(EditorOptions, RenderThreadAndScale) {
    auto o = parse({"--frame-times", "t.json", "--render-frames", "12"});
    ASSERT_TRUE(o);
    EXPECT_FALSE(o->syncRender);              // the render thread is the default
    EXPECT_EQ(o->renderScale, 0.f);           // automatic
    EXPECT_EQ(o->frameTimesPath, "t.json");
    EXPECT_EQ(o->renderFrames, 12u);
    EXPECT_FALSE(o->lastFrame());             // --render-frames is not a frame of the schedule
    o = parse({"--render-frames", "3", "--screenshot", "end.png"});  // taken after the renderer's last frame
    ASSERT_TRUE(o);
    EXPECT_TRUE(o->screenshots.empty());
    EXPECT_EQ(o->finalScreenshot, "end.png");
    o = parse({"--sync", "--render-scale", "0.25"});
    ASSERT_TRUE(o);
    EXPECT_TRUE(o->syncRender);
    EXPECT_FLOAT_EQ(o->renderScale, 0.25f);
    for (const char* bad : {"0", "1.5", "-0.5"})
        EXPECT_NE(errorOf({"--render-scale", bad}).find("option --render-scale: expected a scale in (0, 1]"),
                  std::string::npos)
            << bad;
    EXPECT_NE(errorOf({"--render-scale", "half"}).find("--render-scale"), std::string::npos);
}

// Scripted actions at frame numbers imply --sync (their frames are rendered frames); --render-frames alone keeps
// the render thread. Before, they ran on the render thread, where frame 2 need not have rendered at all.
TEST(EditorOptions, ScriptedActionsImplySync) {
    for (const std::vector<const char*>& args :
         {std::vector<const char*>{"--switch-graph", "b", "--at-frame", "2", "--frames", "6"},
          {"--frames", "6", "--screenshot", "last.png"}, {"--screenshot-at", "1:a.png", "--exit"},
          {"--reload-at", "2", "--frames", "4"}, {"--pause-at", "2", "--frames", "4"},
          {"--frames", "3", "--save-graph", "g.json"}, {"--frames", "3", "--save-outputs", "outputs"}}) {
        auto o = parse(args);
        ASSERT_TRUE(o);
        EXPECT_TRUE(o->syncRender) << args[0];
        EXPECT_TRUE(o->syncImplied) << args[0];
    }
    auto o = parse({"--render-frames", "3", "--screenshot", "end.png", "--save-graph", "g.json"});
    ASSERT_TRUE(o);
    EXPECT_FALSE(o->syncRender);
    o = parse({"--sync", "--frames", "2", "--screenshot", "s.png"});
    ASSERT_TRUE(o);
    EXPECT_FALSE(o->syncImplied) << "asked for";
}

// Output paths that cannot be written are refused at start, naming the option (before: an uncaught
// filesystem_error, exit 134, when the frame came).
TEST(EditorOptions, UnwritableOutputPathsAreRefused) {
    const auto dir = std::filesystem::temp_directory_path() / ("ghost_editor_options_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string file = (dir / "regular").string();
    { std::ofstream(file) << "a file\n"; }
    EXPECT_NE(errorOf({"--frames", "2", "--screenshot", "/proc/x/shot.png"}).find("option --screenshot: "),
              std::string::npos);
    EXPECT_NE(errorOf({"--frames", "2", "--screenshot", (file + "/shot.png").c_str()}).find(file), std::string::npos);
    const std::string at = "1:" + file + "/shot.png";
    EXPECT_NE(errorOf({"--frames", "2", "--screenshot-at", at.c_str()}).find("option --screenshot-at: "),
              std::string::npos);
    const std::string graph = file + "/g.json";
    EXPECT_NE(errorOf({"--frames", "2", "--save-graph", graph.c_str()}).find("option --save-graph: "), std::string::npos);
    EXPECT_NE(errorOf({"--frames", "2", "--save-outputs", file.c_str()}).find("option --save-outputs: "),
              std::string::npos);
    EXPECT_NE(errorOf({"--frame-times", graph.c_str()}).find("option --frame-times: "), std::string::npos);
    std::filesystem::remove_all(dir);
}
