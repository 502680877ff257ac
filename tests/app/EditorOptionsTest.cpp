// EditorOptions: the automation flags parse into the schedule, and bad input fails with a message naming the
// option.
#include <gtest/gtest.h>

#include "core/Error.h"
#include "editor/EditorOptions.h"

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
    EXPECT_NE(errorOf({"--screenshot", "a.png"}).find("--frames N or --exit"), std::string::npos);
    EXPECT_NE(errorOf({"--frames", "3", "--screenshot-at", "5:a.png"}).find("after the last frame"), std::string::npos);
    EXPECT_NE(errorOf({"--resize-at", "1:0x5", "--exit"}).find("--resize-at"), std::string::npos);
    EXPECT_NE(errorOf({"--bogus"}).find("unknown option '--bogus'"), std::string::npos);
}
