// EditorOptions: ghost-editor's command line, parsed with ghost::Cli, and the automation schedule it implies.
// Frames are numbered from 0 in the order they are presented (a minimized window presents nothing).
//
//   --frames N                        exit after N frames (frames 0 .. N-1)
//   --switch-graph NAME --at-frame K  switch to graph NAME before frame K (pairs, repeatable, matched in order)
//   --screenshot-at K:FILE            save frame K, panels included, as PNG (repeatable)
//   --screenshot FILE                 save the last frame (needs --frames or --exit)
//   --resize-at K:WxH                 resize the window before frame K (repeatable)
//   --pause-at K                      pause before frame K (frame K shows frame K-1's image again)
//   --exit                            exit after the last scheduled action (switch, screenshot, resize)
//   --profile FILE                    at exit, write the profiler's capture (the selected graph's events)
//   --reload-at K                     reload shaders before frame K (as F5 does)
//   --save-graph FILE                 at exit, save the selected graph as JSON
//   --save-outputs DIR                at exit, save the selected graph's marked outputs as EXR
//   --frame-times FILE                at exit, write the window's frame intervals and the renderer's frame times
//   --render-frames N                 exit once the renderer has finished N frames (a --screenshot without
//                                     --frames or --exit is of the frame presented after that)
// Rendering: on its own thread and device by default, at --render-scale of the window's size (default: chosen
// from the device and the graph's measured cost, about 100 ms a frame); --sync renders in the window's loop
// instead, one frame per presented frame at scale 1, so scripted runs are a function of the frame number.
// Scripted actions at frame numbers (--switch-graph, --screenshot-at, --screenshot with --frames or --exit,
// --reload-at, --pause-at, and --save-graph / --save-outputs with --frames or --exit) imply --sync, so that their
// frames are rendered frames; every such action happens or the run fails saying why. Their output paths are
// checked for writing at start.
// and for every graph offered:
//   --set PASS.PROPERTY=VALUE         set a pass property before the passes are built (repeatable; applies to
//                                     every graph with a pass of that name, and fails when no graph has one)
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/Cli.h"
#include "core/PropertyOverride.h"

namespace ghost::editor {

struct GraphSwitch {
    uint64_t frame = 0;
    std::string graph;
};
struct ScheduledScreenshot {
    uint64_t frame = 0;
    std::string path;
};
struct ScheduledResize {
    uint64_t frame = 0;
    Resolution size;
};

struct EditorOptions {
    std::string device;
    bool validation = false;
    Resolution resolution{1280, 720};
    bool noUi = false;
    bool noVsync = false;
    bool paused = false;
    bool listGraphs = false;
    std::string screenshotDir = ".";  // where F12 / the Screenshot button write
    // Automation.
    uint64_t frames = 0;  // 0: run until the window closes (or --exit)
    bool exitWhenDone = false;
    std::vector<GraphSwitch> switches;
    std::vector<ScheduledScreenshot> screenshots;
    std::vector<ScheduledResize> resizes;
    std::optional<uint64_t> pauseAt;
    std::string finalScreenshot;
    std::string profilePath;  // --profile: a capture of the last graph's timings (Falcor's layout) at exit
    std::vector<std::string> graphFiles;  // --graph (repeatable); empty: every file in graphs/
    std::string sceneFile;  // --scene; default scenes/default.json unless --no-scene
    bool noScene = false;
    std::vector<uint64_t> reloads;  // --reload-at
    std::string saveGraphPath, saveOutputsDir;
    std::vector<PropertyOverride> propertySets;  // --set, in the order given
    bool syncRender = false;       // --sync: render in the window's loop (deterministic)
    bool syncImplied = false;      // --sync because of scripted actions (parseEditorOptions)
    float renderScale = 0.f;       // --render-scale; 0: automatic (render thread) or 1 (--sync)
    std::string frameTimesPath;    // --frame-times
    uint64_t renderFrames = 0;     // --render-frames: exit after the renderer finished this many (0: no limit)

    // The last frame to present, when the run is scripted to end; nullopt: run until the window closes.
    std::optional<uint64_t> lastFrame() const;
};

// Parses argv; returns nullopt when --help was printed. Throws ghost::Error naming the option on bad input.
std::optional<EditorOptions> parseEditorOptions(int argc, const char* const* argv);

// "K:REST" -> (K, REST); throws naming the option when K is not a frame number or REST is empty.
std::pair<uint64_t, std::string> parseFramePrefixed(const std::string& option, const std::string& text,
                                                    const std::string& restName);

}  // namespace ghost::editor
