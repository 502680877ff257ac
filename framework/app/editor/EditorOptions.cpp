// EditorOptions: the editor's command line and automation schedule (see EditorOptions.h).
#include "editor/EditorOptions.h"

#include <algorithm>
#include <charconv>

#include "core/Error.h"
#include "core/File.h"

namespace ghost::editor {

namespace fs = std::filesystem;

std::pair<uint64_t, std::string> parseFramePrefixed(const std::string& option, const std::string& text,
                                                    const std::string& restName) {
    const auto colon = text.find(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == text.size())
        fail("option ", option, ": expected FRAME:", restName, " (e.g. 3:", restName, "), got '", text, "'");
    uint64_t frame = 0;
    const char* end = text.data() + colon;
    auto [ptr, ec] = std::from_chars(text.data(), end, frame);
    if (ec != std::errc() || ptr != end)
        fail("option ", option, ": expected a frame number before ':', got '", text.substr(0, colon), "'");
    return {frame, text.substr(colon + 1)};
}

std::optional<uint64_t> EditorOptions::lastFrame() const {
    if (frames > 0) return frames - 1;
    if (!exitWhenDone) return std::nullopt;
    uint64_t last = 0;
    for (const auto& s : switches) last = std::max(last, s.frame);
    for (const auto& s : screenshots) last = std::max(last, s.frame);
    for (const auto& r : resizes) last = std::max(last, r.frame);
    for (uint64_t k : reloads) last = std::max(last, k);
    if (pauseAt) last = std::max(last, *pauseAt);
    return last;
}

std::optional<EditorOptions> parseEditorOptions(int argc, const char* const* argv) {
    EditorOptions o;
    std::vector<std::string> switchGraphs, atFrames, screenshotsAt, resizesAt, reloadsAt, sets;
    uint64_t pauseAt = 0;
    Cli cli("ghost-editor",
            "The interactive editor: shows the selected graph's output with ImGui panels (graph selector, profiler,\n"
            "camera, status). Mouse: left-drag orbits, right-drag looks, wheel dollies; W/A/S/D/Q/E fly (Shift: "
            "faster);\nP pauses, N steps one frame, F12 saves a screenshot, Esc quits.\n"
            "Frames count from 0 in presentation order. Automation example:\n"
            "  ghost-editor --res 320x240 --switch-graph test_pattern_sharp --at-frame 3 \\\n"
            "               --screenshot-at 2:before.png --screenshot-at 4:after.png --exit");
    cli.option("--graph", o.graphFiles, "FILE", "a graph file to offer (repeatable; default: every file in graphs/)")
        .option("--scene", o.sceneFile, "FILE", "scene file (JSON); default scenes/default.json")
        .flag("--no-scene", o.noScene, "run without a scene (graphs that need one then report it)")
        .option("--device", o.device, "NAME", "pick the device whose name contains NAME (or GHOST_DEVICE)")
        .flag("--validation", o.validation,
              "enable the Vulkan validation layers; any message makes the exit status non-zero")
        .option("--res", o.resolution, "WxH", "window size (default 1280x720)")
        .option("--set", sets, "PASS.PROPERTY=VALUE",
                "set a pass property in every graph with that pass (repeatable; VALUE is JSON or a bare word)")
        .flag("--no-ui", o.noUi, "no ImGui panels: the window shows the rendered image only")
        .flag("--no-vsync", o.noVsync, "present without waiting for vertical sync (mailbox/immediate)")
        .flag("--paused", o.paused, "start paused (the first frame still renders)")
        .flag("--list-graphs", o.listGraphs, "print the graphs that can be selected and exit")
        .option("--screenshot-dir", o.screenshotDir, "DIR", "where F12 and the Screenshot button write (default .)")
        .option("--frames", o.frames, "N", "exit after N frames")
        .option("--switch-graph", switchGraphs, "NAME", "switch to graph NAME at the frame of the matching --at-frame")
        .option("--at-frame", atFrames, "K", "the frame of the preceding --switch-graph (one per --switch-graph)")
        .option("--screenshot-at", screenshotsAt, "K:FILE", "save frame K (with panels) as PNG; repeatable")
        .option("--screenshot", o.finalScreenshot, "FILE", "save the last frame as PNG (needs --frames or --exit)")
        .option("--resize-at", resizesAt, "K:WxH", "resize the window before frame K; repeatable")
        .option("--pause-at", pauseAt, "K", "pause before frame K (P resumes)")
        .flag("--exit", o.exitWhenDone, "exit after the last scheduled switch, screenshot or resize")
        .option("--reload-at", reloadsAt, "K", "reload shaders before frame K, as F5 does; repeatable")
        .option("--save-graph", o.saveGraphPath, "FILE", "at exit, save the selected graph as JSON")
        .option("--save-outputs", o.saveOutputsDir, "DIR", "at exit, save the selected graph's marked outputs as EXR")
        .option("--profile", o.profilePath, "FILE",
                "at exit, write the timings since the last graph switch as a capture (Falcor's JSON layout)")
        .flag("--sync", o.syncRender,
              "render in the window's loop, one frame per presented frame at scale 1 (deterministic; the window "
              "waits for each frame)")
        .option("--render-scale", o.renderScale, "S",
                "render at S times the window's size, in (0, 1] (default: chosen so a frame takes about 100 ms)")
        .option("--frame-times", o.frameTimesPath, "FILE",
                "at exit, write the window's frame intervals and the renderer's frame times (JSON)")
        .option("--render-frames", o.renderFrames, "N", "exit once the renderer has finished N frames");
    if (!cli.parse(argc, argv)) return std::nullopt;
    if (cli.given("--pause-at")) o.pauseAt = pauseAt;
    if (cli.given("--render-scale") && !(o.renderScale > 0.f && o.renderScale <= 1.f))
        fail("option --render-scale: expected a scale in (0, 1], got ", o.renderScale);
    for (const auto& s : sets) o.propertySets.push_back(parsePropertyOverride(s));

    if (switchGraphs.size() != atFrames.size())
        fail("option --switch-graph: each --switch-graph needs one --at-frame (got ", switchGraphs.size(),
             " --switch-graph and ", atFrames.size(), " --at-frame)");
    for (size_t i = 0; i < switchGraphs.size(); ++i) {
        uint64_t frame = 0;
        const std::string& t = atFrames[i];
        auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), frame);
        if (t.empty() || ec != std::errc() || ptr != t.data() + t.size())
            fail("option --at-frame: expected a frame number, got '", t, "'");
        if (switchGraphs[i].empty()) fail("option --switch-graph: expected a graph name, got ''");
        o.switches.push_back({frame, switchGraphs[i]});
    }
    std::stable_sort(o.switches.begin(), o.switches.end(),
                     [](const GraphSwitch& a, const GraphSwitch& b) { return a.frame < b.frame; });
    for (const auto& s : screenshotsAt) {
        auto [frame, path] = parseFramePrefixed("--screenshot-at", s, "FILE");
        o.screenshots.push_back({frame, path});
    }
    for (const auto& t : reloadsAt) {
        uint64_t frame = 0;
        auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), frame);
        if (t.empty() || ec != std::errc() || ptr != t.data() + t.size())
            fail("option --reload-at: expected a frame number, got '", t, "'");
        o.reloads.push_back(frame);
    }
    for (const auto& r : resizesAt) {
        auto [frame, size] = parseFramePrefixed("--resize-at", r, "WxH");
        o.resizes.push_back({frame, Cli::parseResolution("--resize-at", size)});
    }
    if (!o.finalScreenshot.empty() && !o.lastFrame() && o.renderFrames == 0)
        fail("option --screenshot: the last frame is unknown; add --frames N, --exit or --render-frames N");
    if (const auto last = o.lastFrame()) {
        for (const auto& s : o.switches)
            if (s.frame > *last)
                fail("--switch-graph ", s.graph, " --at-frame ", s.frame, " is after the last frame (", *last, ")");
        for (const auto& s : o.screenshots)
            if (s.frame > *last)
                fail("--screenshot-at ", s.frame, ":", s.path, " is after the last frame (", *last, ")");
    }
    if (!o.finalScreenshot.empty() && o.lastFrame()) o.screenshots.push_back({*o.lastFrame(), o.finalScreenshot});
    // Scripted actions name presented frames; on the render thread a presented frame need not have rendered (the
    // first frame may still be compiling at frame 6), so a switch, a screenshot, a reload or a pause at a frame
    // number, or a save after --frames / --exit, renders every frame in the window's loop: --sync is implied.
    const bool scheduled = !o.switches.empty() || !o.screenshots.empty() || !o.reloads.empty() || o.pauseAt;
    const bool saveAtEnd = (!o.saveGraphPath.empty() || !o.saveOutputsDir.empty()) && o.lastFrame();
    if (!o.syncRender && (scheduled || saveAtEnd)) o.syncRender = o.syncImplied = true;
    // Outputs that cannot be written are refused now, not when the run reaches them.
    for (const auto& s : o.screenshots)
        checkWritable(s.path, s.path == o.finalScreenshot ? "option --screenshot" : "option --screenshot-at");
    if (!o.saveGraphPath.empty()) checkWritable(o.saveGraphPath, "option --save-graph");
    if (!o.saveOutputsDir.empty()) checkWritable(fs::path(o.saveOutputsDir) / "output.exr", "option --save-outputs");
    if (!o.profilePath.empty()) checkWritable(o.profilePath, "option --profile");
    if (!o.frameTimesPath.empty()) checkWritable(o.frameTimesPath, "option --frame-times");
    return o;
}

}  // namespace ghost::editor
