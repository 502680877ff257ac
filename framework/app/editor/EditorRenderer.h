// EditorRenderer: what the editor shows. Each registered renderer is one entry of the graph selector
// (GraphRenderer: a render graph file). The editor owns the window,
// the swapchain and the UI; a renderer records its frame into the editor's command list and returns the texture
// to display.
//
// Lifecycle, as the editor drives it:
//   activate()                      it became the selected renderer (start, graph switch): drop accumulation and
//                                   temporal history; compile lazily here or on the first resize/render
//   resize(w, h)                    before the first render after activate() and whenever the output size changes
//   render(cmd, ctx) -> texture     once per rendered frame (not while paused, except single steps)
//   renderUI(ui)                    every UI frame while selected, inside the editor's "Graph" panel
// activate() and resize() are called with the device idle, so they may free resources earlier frames used. A
// render() that recompiles (a property edit) must itself wait for the device before freeing anything: up to
// Presenter::kFramesInFlight earlier frames may still be running. The command list passed to render() is the
// frame's only one; the editor submits it after drawing the display texture and the panels.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "core/Error.h"

namespace ghost {
class Profiler;
class Ui;
}  // namespace ghost

namespace ghost::gpu {
class CommandList;
class Texture;
}  // namespace ghost::gpu

namespace ghost::editor {

class ScopeTimer;

// The camera as plain numbers (world space, right-handed, +Y up; DESIGN.md's conventions).
struct CameraState {
    std::array<float, 3> position{0.f, 1.f, 4.f};
    std::array<float, 3> target{0.f, 0.5f, 0.f};
    std::array<float, 3> up{0.f, 1.f, 0.f};
    float fovYDegrees = 45.f;
};

struct FrameContext {
    uint64_t frameIndex = 0;   // frames this renderer has rendered since its last activate()
    uint64_t editorFrame = 0;  // the editor's frame number (what --at-frame and --screenshot-at count)
    double timeSeconds = 0.0;  // animation time: advances 1/60 s per rendered frame, so runs are reproducible
    CameraState camera;
    // Since the previous rendered frame. Motion restarts accumulation and keeps temporal history (passes reproject
    // it); a cut (a camera jump, a material edit, a sequence looping back, the camera source switched) also makes
    // history invalid. See historyChange().
    bool cameraChanged = false;  // the camera moved (orbit, fly, an animated camera)
    bool sceneChanged = false;   // a volume sequence advanced
    bool cut = false;            // a discontinuity
    // GPU scopes by name: timer.begin(cmd, "Pass") ... timer.end(cmd, "Pass") become the profiler event
    // "/frame/<renderer name>/Pass/gpu_time", shown in the profiler panel.
    ScopeTimer* timer = nullptr;
    // Where per-pass times go (a renderer with its own timing records into it directly, same event names).
    Profiler* profiler = nullptr;
};

// What a renderer does with its graph's history for a frame: nothing, restart accumulation (continuous motion:
// GraphRunner::restartAccumulation), or reset history (a cut: GraphRunner::resetHistory). The first frame after
// activate() is already fresh.
enum class HistoryChange { None, RestartAccumulation, Reset };
inline HistoryChange historyChange(const FrameContext& ctx) {
    if (ctx.frameIndex == 0) return HistoryChange::None;
    if (ctx.cut) return HistoryChange::Reset;
    if (ctx.cameraChanged || ctx.sceneChanged) return HistoryChange::RestartAccumulation;
    return HistoryChange::None;
}

class EditorRenderer {
public:
    virtual ~EditorRenderer() = default;
    // Unique; what the selector shows and what --switch-graph names.
    virtual std::string name() const = 0;
    virtual std::string description() const { return {}; }
    virtual void activate() {}
    virtual void resize(uint32_t width, uint32_t height) = 0;
    // Records the frame. Returns a 2D texture with display-referred values in [0,1] (tone-mapped and
    // sRGB-encoded), RGBA8Unorm (preferred) or RGBA32Float; the editor scales it to fit the window.
    virtual std::shared_ptr<gpu::Texture> render(gpu::CommandList& cmd, const FrameContext& ctx) = 0;
    virtual void renderUI(Ui& ui) { (void)ui; }
    // Waits for its frames and moves their pending GPU timings into the profiler (before a switch away, at exit).
    virtual void finish() {}
    // Recompile the renderer's shaders (F5), keeping the last good programs when a compile fails.
    virtual void reload() {}
    // The last compile or reload error ("" when none), for the status line.
    virtual std::string lastError() const { return {}; }
    // Save the graph (JSON) and every marked output (EXR); renderers without a graph refuse.
    virtual void saveGraph(const std::string& path) { fail("'", name(), "' has no graph to save to '", path, "'"); }
    virtual void saveOutputs(const std::string& dir) { fail("'", name(), "' has no outputs to save to '", dir, "'"); }
};

}  // namespace ghost::editor
