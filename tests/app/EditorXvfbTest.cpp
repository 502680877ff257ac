// The editor end to end, under a virtual display it starts itself (xvfb-run): it renders frames at 320x240 with
// validation on, switches graph, saves screenshots before and after, and exits 0 with no validation message.
// The screenshots must be non-blank and differ; a second run without panels (--no-ui) shows that the panels are
// drawn over the rendered image (same image where there is no panel, different where there is), that pause
// freezes the image, and that a window resize rebuilds the swapchain (the last screenshot has the new size). The
// profile capture written at exit holds the selected graph's GPU pass times.
#include <gtest/gtest.h>
#include <png.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

struct Png {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba;
    const uint8_t* at(uint32_t x, uint32_t y) const { return &rgba[(size_t(y) * width + x) * 4]; }
};

Png readPng(const fs::path& path) {
    Png out;
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&image, path.c_str())) {
        ADD_FAILURE() << "cannot read " << path << ": " << image.message;
        return out;
    }
    image.format = PNG_FORMAT_RGBA;
    out.width = image.width;
    out.height = image.height;
    out.rgba.resize(PNG_IMAGE_SIZE(image));
    if (!png_image_finish_read(&image, nullptr, out.rgba.data(), 0, nullptr)) {
        ADD_FAILURE() << "cannot decode " << path << ": " << image.message;
        out = {};
    }
    return out;
}

// Standard deviation of the luminance: 0 for a blank (single-colour) image.
double luminanceStdDev(const Png& p) {
    double sum = 0, sum2 = 0;
    const size_t n = size_t(p.width) * p.height;
    for (size_t i = 0; i < n; ++i) {
        const uint8_t* c = &p.rgba[i * 4];
        const double y = 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
        sum += y;
        sum2 += y * y;
    }
    const double mean = sum / double(n);
    return std::sqrt(std::max(0.0, sum2 / double(n) - mean * mean));
}

// Fraction of pixels in [x0,x1) x [y0,y1) whose RGB differ by more than `tolerance` in any channel.
double differingFraction(const Png& a, const Png& b, uint32_t x0, uint32_t y0, uint32_t x1, uint32_t y1,
                         int tolerance = 2) {
    size_t differ = 0, total = 0;
    for (uint32_t y = y0; y < y1; ++y)
        for (uint32_t x = x0; x < x1; ++x, ++total) {
            const uint8_t *p = a.at(x, y), *q = b.at(x, y);
            for (int c = 0; c < 3; ++c)
                if (std::abs(int(p[c]) - int(q[c])) > tolerance) {
                    differ++;
                    break;
                }
        }
    return total ? double(differ) / double(total) : 0.0;
}

std::string readFile(const fs::path& p) {
    std::ifstream f(p);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

bool haveXvfbRun() {
    return std::system("command -v xvfb-run > /dev/null 2>&1") == 0;
}

// Runs the editor under xvfb-run with `args`; returns its exit status, output in `log`.
int runEditor(const fs::path& dir, const std::string& args, const std::string& logName, std::string& log) {
    const fs::path logPath = dir / logName;
    const std::string cmd = "cd '" + dir.string() + "' && timeout 180 xvfb-run -a -s '-screen 0 1280x800x24' '" +
                            std::string(GHOST_EDITOR_BIN) + "' " + args + " > '" + logPath.string() + "' 2>&1";
    const int status = std::system(cmd.c_str());
    log = readFile(logPath);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The two scene-free graphs the test switches between, rendered in the window's loop (--sync), so that each
// presented frame is a function of its number.
const std::string kGraphs = std::string("--sync --graph ") + GHOST_SOURCE_DIR + "/graphs/test_pattern.json --graph " +
                            GHOST_SOURCE_DIR + "/graphs/test_pattern_sharp.json ";

// The window's frame intervals and waits from --frame-times, without the first kStartupFrames (window, swapchain
// and font creation; the render thread making its device and loading the scene). The bound: at least 20 frames a
// second (median interval at most boundMs), 95% of the intervals within 1.5 x boundMs (the machine's scheduling
// is not ours), and no frame waiting more than boundMs for the renderer (the render thread's lock, or with --sync
// the graph's frame). Returns what breaks it ("" when nothing) and prints the distributions.
constexpr size_t kStartupFrames = 5;
std::string checkWindowFrameTimes(const nlohmann::json& times, double boundMs, const std::string& label) {
    std::vector<double> ms = times.at("ui_frame_ms").get<std::vector<double>>();
    std::vector<double> wait = times.at("ui_wait_ms").get<std::vector<double>>();
    if (ms.size() <= kStartupFrames + 10 || wait.size() < ms.size())
        return "only " + std::to_string(ms.size()) + " window frames";
    ms.erase(ms.begin(), ms.begin() + kStartupFrames);
    wait.erase(wait.begin(), wait.begin() + kStartupFrames + 1);  // wait[i] belongs to frame i, ms[i] ends it
    auto quantiles = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return [v](double q) { return v[size_t(q * double(v.size() - 1) + 0.5)]; };
    };
    const auto interval = quantiles(ms), waited = quantiles(wait);
    size_t over = 0;
    for (double v : ms) over += v > boundMs ? 1 : 0;
    std::printf("%s: %zu window frames, interval ms: min %.1f, median %.1f, p90 %.1f, p95 %.1f, p99 %.1f, max %.1f "
                "(%zu over %.0f); waited ms: median %.1f, p99 %.1f, max %.1f; renderer: %s frames at %s, median "
                "%.0f ms\n",
                label.c_str(), ms.size(), interval(0), interval(0.5), interval(0.9), interval(0.95), interval(0.99),
                interval(1), over, boundMs, waited(0.5), waited(0.99), waited(1),
                times.at("render").at("count").dump().c_str(), times.at("render_size").dump().c_str(),
                times.at("render").at("median").get<double>());
    std::string why;
    if (interval(0.5) > boundMs) why += "median interval " + std::to_string(interval(0.5)) + " ms; ";
    if (interval(0.95) > 1.5 * boundMs) why += "95th percentile interval " + std::to_string(interval(0.95)) + " ms; ";
    if (waited(1) > boundMs) why += "a frame waited " + std::to_string(waited(1)) + " ms; ";
    return why;
}

class EditorXvfb : public ::testing::Test {
protected:
    void SetUp() override {
        if (!haveXvfbRun())
            GTEST_SKIP() << "xvfb-run is not installed (on Debian: apt-get install xvfb xauth); the editor test "
                            "needs a virtual display";
        dir = fs::temp_directory_path() / ("ghost_editor_test_" + std::to_string(::getpid()));
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override {
        if (dir.empty()) return;
        if (HasFailure())
            std::printf("editor test files kept in %s\n", dir.c_str());
        else
            fs::remove_all(dir);
    }
    fs::path dir;
};

void expectCleanRun(int status, const std::string& log) {
    EXPECT_EQ(status, 0) << log;
    EXPECT_NE(log.find("ghost-editor: validation messages: 0"), std::string::npos) << log;
    EXPECT_EQ(log.find("[vulkan validation]"), std::string::npos) << log;
}

}  // namespace

TEST_F(EditorXvfb, SwitchesGraphAndDrawsPanels) {
    // Run 1: panels on; switch graph at frame 3; screenshots of frame 2 (before) and 4 (after).
    std::string log;
    int status = runEditor(dir,
                           kGraphs + "--validation --res 320x240 --no-vsync --switch-graph test_pattern_sharp --at-frame 3 "
                           "--screenshot-at 2:before.png --screenshot-at 4:after.png --frames 8 "
                           "--profile profile.json",
                           "ui.log", log);
    expectCleanRun(status, log);
    EXPECT_NE(log.find("graph: test_pattern_sharp (frame 3)"), std::string::npos) << log;
    ASSERT_TRUE(fs::exists(dir / "before.png") && fs::exists(dir / "after.png")) << log;

    // The profiler got the new graph's pass times from the GPU timer (frames 3..7) and the editor's own scopes.
    ASSERT_TRUE(fs::exists(dir / "profile.json")) << log;
    const auto profile = nlohmann::json::parse(readFile(dir / "profile.json"));
    const auto& events = profile.at("events");
    for (const char* e : {"/frame/test_pattern_sharp/Pattern/gpu_time", "/frame/editor/present/gpu_time"}) {
        ASSERT_TRUE(events.contains(e)) << e << " missing from\n" << profile.dump(1);
        EXPECT_EQ(events.at(e).at("records").size(), 5u) << e;
    }
    EXPECT_FALSE(events.contains("/frame/test_pattern/Pattern/gpu_time")) << "events survived the switch";

    // Run 2: no panels; the same frame 2 (rendering is a function of the frame number), then a resize.
    std::string logNoUi;
    status = runEditor(dir,
                       kGraphs + "--validation --res 320x240 --no-vsync --no-ui --screenshot-at 1:frame1-noui.png "
                       "--screenshot-at 2:before-noui.png --pause-at 3 --screenshot-at 4:paused-noui.png "
                       "--resize-at 5:400x300 --screenshot-at 6:resized.png --exit",
                       "noui.log", logNoUi);
    expectCleanRun(status, logNoUi);
    for (const char* f : {"frame1-noui.png", "before-noui.png", "paused-noui.png", "resized.png"})
        ASSERT_TRUE(fs::exists(dir / f)) << f << " missing\n" << logNoUi;

    const Png before = readPng(dir / "before.png"), after = readPng(dir / "after.png");
    const Png plain = readPng(dir / "before-noui.png"), resized = readPng(dir / "resized.png");
    ASSERT_EQ(before.width, 320u);
    ASSERT_EQ(before.height, 240u);
    ASSERT_EQ(after.width, 320u);
    ASSERT_EQ(plain.width, 320u);
    ASSERT_EQ(plain.height, 240u);

    // Non-blank, and the switch changed the picture.
    EXPECT_GT(luminanceStdDev(before), 10.0);
    EXPECT_GT(luminanceStdDev(after), 10.0);
    EXPECT_GT(luminanceStdDev(plain), 10.0);
    const double switched = differingFraction(before, after, 0, 0, 320, 240);
    EXPECT_GT(switched, 0.5) << "graph switch changed only " << switched * 100 << "% of the pixels";

    // Panels: the status line (top-left) covers the image in the UI run; in a 320x240 window the panels start
    // collapsed, so below their title bars (y >= 100) the rendered image shows unchanged; overall, panels cover
    // part of the window but not all of it.
    const double status_ = differingFraction(before, plain, 8, 8, 160, 20);
    EXPECT_GT(status_, 0.3) << "status line region differs from the plain image in only " << status_ * 100 << "%";
    const double below = differingFraction(before, plain, 0, 100, 320, 240);
    EXPECT_LT(below, 0.01) << "the image below the panels differs from the plain one in " << below * 100 << "%";
    const double overall = differingFraction(before, plain, 0, 0, 320, 240);
    EXPECT_GT(overall, 0.1);
    EXPECT_LT(overall, 0.9);

    // Animation runs frame to frame; paused before frame 3, frame 4 still shows frame 2.
    const Png frame1 = readPng(dir / "frame1-noui.png"), paused = readPng(dir / "paused-noui.png");
    ASSERT_EQ(paused.width, 320u);
    EXPECT_GT(differingFraction(frame1, plain, 0, 0, 320, 240), 0.002) << "the test pattern does not animate";  // the disc moves a pixel a frame
    EXPECT_EQ(differingFraction(paused, plain, 0, 0, 320, 240, 0), 0.0) << "pause did not freeze the image";

    // Resize: the swapchain was rebuilt at the new window size, and the renderer re-sized its output.
    EXPECT_EQ(resized.width, 400u);
    EXPECT_EQ(resized.height, 300u);
    EXPECT_GT(luminanceStdDev(resized), 10.0);
    EXPECT_NE(logNoUi.find("resize: 400x300"), std::string::npos) << logNoUi;
}

TEST_F(EditorXvfb, UnknownGraphFails) {
    std::string log;
    const int status = runEditor(dir, kGraphs + "--switch-graph no-such-graph --at-frame 1 --exit", "bad.log", log);
    EXPECT_NE(status, 0) << log;
    EXPECT_NE(log.find("unknown graph 'no-such-graph' (graphs: test_pattern, test_pattern_sharp)"), std::string::npos)
        << log;
}

TEST_F(EditorXvfb, BadFlagFails) {
    std::string log;
    const int status = runEditor(dir, "--screenshot-at nope", "flag.log", log);
    EXPECT_NE(status, 0) << log;
    EXPECT_NE(log.find("--screenshot-at"), std::string::npos) << log;
}

TEST_F(EditorXvfb, ReloadsShadersAndSavesTheGraphAndItsOutputs) {
    std::string log;
    const int status = runEditor(dir,
                                 kGraphs + "--validation --res 160x120 --no-vsync --reload-at 2 --frames 4 "
                                           "--save-graph saved.json --save-outputs outputs",
                                 "save.log", log);
    expectCleanRun(status, log);
    EXPECT_NE(log.find("shaders reloaded"), std::string::npos) << log;
    // The saved graph is the file it came from, byte for byte (properties mirror the passes exactly).
    ASSERT_TRUE(fs::exists(dir / "saved.json")) << log;
    EXPECT_EQ(readFile(dir / "saved.json"), readFile(std::string(GHOST_SOURCE_DIR) + "/graphs/test_pattern.json"));
    EXPECT_TRUE(fs::exists(dir / "outputs/Blur.output.exr")) << log;
    EXPECT_TRUE(fs::exists(dir / "outputs/Pattern.output.exr")) << log;
}

TEST_F(EditorXvfb, SetOverridesPropertiesAndBadOnesFail) {
    std::string log;
    int status = runEditor(dir,
                           kGraphs +
                               "--res 160x120 --no-vsync --no-ui --frames 2 --set Pattern.checkerSize=4 "
                               "--set Blur.radius=3 --save-graph saved.json",
                           "set.log", log);
    ASSERT_EQ(status, 0) << log;
    const auto saved = nlohmann::json::parse(readFile(dir / "saved.json"));
    EXPECT_EQ(saved["passes"][0]["properties"]["checkerSize"], 4) << saved.dump(1);
    EXPECT_EQ(saved["passes"][1]["properties"]["radius"], 3) << saved.dump(1);

    status = runEditor(dir, kGraphs + "--frames 1 --set Nope.radius=1", "setpass.log", log);
    EXPECT_NE(status, 0) << log;
    EXPECT_NE(log.find("--set Nope.radius=1: no graph has a pass 'Nope'"), std::string::npos) << log;
    EXPECT_NE(log.find("Pattern, Blur"), std::string::npos) << log;

    status = runEditor(dir, kGraphs + "--res 160x120 --no-vsync --no-ui --frames 1 --set Blur.radius=99",
                       "setvalue.log", log);
    EXPECT_NE(status, 0) << log;
    EXPECT_NE(
        log.find("property 'radius': expected at most 32, got 99 (set on the command line: --set Blur.radius=99)"),
        std::string::npos)
        << log;
}

TEST_F(EditorXvfb, ShowsTheDefaultSceneThroughASceneGraph) {
    std::string log;
    const std::string graph = std::string("--sync --graph ") + GHOST_SOURCE_DIR + "/graphs/scene_debug.json ";
    const int status = runEditor(dir, graph + "--validation --res 160x120 --no-vsync --no-ui --frames 3 --screenshot scene.png",
                                 "scene.log", log);
    expectCleanRun(status, log);
    EXPECT_NE(log.find("scene: "), std::string::npos) << log;
    ASSERT_TRUE(fs::exists(dir / "scene.png")) << log;
    const Png shot = readPng(dir / "scene.png");
    EXPECT_EQ(shot.width, 160u);
    EXPECT_GT(luminanceStdDev(shot), 10.0) << "the scene rendered flat";
}

// The default mode: the graph renders on its own thread and device. A run with validation on both devices and
// panels ends cleanly after the renderer's 10th frame, and the window shows the rendered image. (When the window
// reaches a scheduled frame depends on the machine here, so graph switches are tested with --sync above.)
TEST_F(EditorXvfb, RendersOnItsOwnThreadWithoutValidationMessages) {
    const std::string graph = std::string("--graph ") + GHOST_SOURCE_DIR + "/graphs/test_pattern.json ";
    std::string log;
    const int status = runEditor(
        dir, graph + "--validation --res 320x240 --no-vsync --render-frames 10 --screenshot last.png --frame-times times.json",
        "async.log", log);
    expectCleanRun(status, log);
    EXPECT_NE(log.find("render thread: its own"), std::string::npos) << log;
    EXPECT_NE(log.find("graph: test_pattern ("), std::string::npos) << log;
    const auto times = nlohmann::json::parse(readFile(dir / "times.json"));
    EXPECT_TRUE(times.at("render_thread").get<bool>());
    EXPECT_GE(times.at("render").at("count").get<int>(), 10) << times.dump(1);
    const Png last = readPng(dir / "last.png");
    EXPECT_EQ(last.width, 320u);
    EXPECT_GT(luminanceStdDev(last), 10.0) << "the window did not show the rendered image";
}

// Goal 3 of issue 13: the window redraws at 20 fps or more at the default 1280x720 while the costliest graph
// (the reference: 16 paths per pixel a frame) renders, with the render scale chosen automatically. The renderer
// must finish frames meanwhile (the run ends after 6), so the bound is met while it works, not instead. The same
// check on a run that renders in the window's loop (--sync, a fixed scale at which a frame takes far over 50 ms)
// must fail: the bound can fail.
TEST_F(EditorXvfb, WindowStaysInteractiveWhileTheReferenceGraphRenders) {
    constexpr double kBoundMs = 50.0;  // 20 frames per second
    const std::string graph = std::string("--graph ") + GHOST_SOURCE_DIR + "/graphs/reference.json ";
    std::string log;
    int status = runEditor(dir, graph + "--render-frames 6 --frame-times async.json", "async.log", log);
    ASSERT_EQ(status, 0) << log;
    const auto async = nlohmann::json::parse(readFile(dir / "async.json"));
    EXPECT_TRUE(async.at("render_thread").get<bool>());
    EXPECT_EQ(async.at("window"), nlohmann::json({1280, 720}));
    EXPECT_GE(async.at("render").at("count").get<int>(), 6);
    const std::string why = checkWindowFrameTimes(async, kBoundMs, "render thread, automatic scale");
    EXPECT_EQ(why, "") << log;
    // The automatic scale aimed a frame at about 100 ms.
    EXPECT_LT(async.at("render_scale").get<double>(), 1.0);

    status = runEditor(dir, graph + "--sync --render-scale 0.0625 --frames 18 --frame-times sync.json", "sync.log", log);
    ASSERT_EQ(status, 0) << log;
    const auto sync = nlohmann::json::parse(readFile(dir / "sync.json"));
    EXPECT_NE(checkWindowFrameTimes(sync, kBoundMs, "window's loop, scale 0.0625"), "")
        << "a window that waits for every frame of the reference graph passed the bound";
}

// The scripted options without --sync (the default, threaded mode): they imply --sync, so the switch happens at its
// frame, every frame is rendered, the screenshot is of a rendered frame and the saves are written. Before, the
// switch never happened ("1 rendered, last graph 'test_pattern'"), and --save-graph wrote nothing with exit 0.
TEST_F(EditorXvfb, ScriptedActionsHappenInTheDefaultThreadedMode) {
    std::string log;
    const std::string graphs = std::string("--graph ") + GHOST_SOURCE_DIR + "/graphs/test_pattern.json --graph " +
                               GHOST_SOURCE_DIR + "/graphs/test_pattern_sharp.json ";
    const int status = runEditor(dir,
                                 graphs + "--validation --res 160x90 --no-vsync --no-ui --frames 6 --switch-graph "
                                          "test_pattern_sharp --at-frame 2 --screenshot last.png --save-graph saved.json "
                                          "--save-outputs outputs --exit",
                                 "threaded.log", log);
    expectCleanRun(status, log);
    EXPECT_NE(log.find("(--sync implied)"), std::string::npos) << log;
    EXPECT_NE(log.find("graph: test_pattern_sharp (frame 2)"), std::string::npos) << log;
    EXPECT_NE(log.find("6 frames presented, 6 rendered, last graph 'test_pattern_sharp'"), std::string::npos) << log;
    ASSERT_TRUE(fs::exists(dir / "last.png")) << log;
    const Png last = readPng(dir / "last.png");
    ASSERT_EQ(last.width, 160u);
    EXPECT_GT(luminanceStdDev(last), 10.0) << "the screenshot shows no rendered frame";
    EXPECT_TRUE(fs::exists(dir / "saved.json")) << log;
    EXPECT_FALSE(fs::is_empty(dir / "outputs")) << log;
}

// Outputs that cannot be written are refused at start, naming the option and the path (before: exit 134 from an
// uncaught filesystem_error when the frame was reached).
TEST_F(EditorXvfb, UnwritableOutputPathsAreRefusedAtStart) {
    std::ofstream(dir / "regular") << "a file, not a folder\n";
    const std::string underFile = (dir / "regular" / "shot.png").string();
    for (const std::string& args : {kGraphs + "--frames 2 --screenshot /proc/x/shot.png",
                                    kGraphs + "--frames 2 --screenshot " + underFile,
                                    kGraphs + "--frames 3 --screenshot-at 1:" + underFile,
                                    kGraphs + "--frames 2 --save-graph " + underFile}) {
        std::string log;
        const int status = runEditor(dir, args, "unwritable.log", log);
        EXPECT_EQ(status, 1) << args << "\n" << log;
        EXPECT_NE(log.find("ghost-editor: option --"), std::string::npos) << log;
        EXPECT_EQ(log.find("terminate called"), std::string::npos) << log;
        EXPECT_EQ(log.find("frames presented"), std::string::npos) << "refused before the window\n" << log;
    }
}
