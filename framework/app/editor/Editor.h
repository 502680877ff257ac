// Editor: ghost-editor's window and main loop. It opens a GLFW window, creates the device with presentation, a
// Presenter (swapchain) and an ImGuiRenderer (panels), and each frame: applies the automation schedule (graph
// switches, window resizes), reads camera input, lets the selected renderer record its frame, draws its display
// texture with the panels on top, presents, and saves screenshots. Renderers are registered as entries (name,
// description, factory) and instantiated the first time they are selected, like a lazily compiled graph.
//
// Panels: a status line (device, resolution, frame, fps, graph), "Graph" (selector, pause / step / screenshot,
// the renderer's own UI), "Profiler" (per-scope GPU ms: last, moving average, history plot), "Camera".
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/SceneCut.h"
#include "core/Profiler.h"
#include "editor/CameraController.h"
#include "editor/EditorOptions.h"
#include "editor/EditorRenderer.h"
#include "gpu/Gpu.h"

struct GLFWwindow;

namespace ghost {
class Scene;
}

namespace ghost::gpu {
class Presenter;
class ImGuiRenderer;
}  // namespace ghost::gpu

namespace ghost::editor {

class ScopeTimer;

struct RendererEntry {
    std::string name;
    std::string description;
    // The scene is shared by every renderer (null when the editor runs without one).
    std::function<std::unique_ptr<EditorRenderer>(gpu::DevicePtr, Scene*)> create;
};

class Editor {
public:
    // Throws ghost::Error when a --switch-graph names no entry, or the window or device cannot be created.
    Editor(const EditorOptions& options, std::vector<RendererEntry> renderers);
    ~Editor();
    Editor(const Editor&) = delete;
    Editor& operator=(const Editor&) = delete;

    // Runs until the window closes or the schedule ends. Returns the exit status: non-zero when validation is on
    // and reported anything, or when the selected graph ends with an error (it did not compile).
    int run();

    const gpu::DevicePtr& device() const { return mDevice; }
    uint64_t framesPresented() const { return mFrame; }

private:
    struct Slot {
        RendererEntry entry;
        std::unique_ptr<EditorRenderer> renderer;
        uint32_t width = 0, height = 0;  // size last passed to resize()
    };

    void createDeviceAndPresenter();
    void loadScene();
    // Moves the scene to this frame's time and camera; sets ctx.sceneChanged (a sequence advanced, an animated
    // camera moved) and ctx.cut (a material edit, a sequence looped back).
    void updateScene(FrameContext& ctx);
    void select(size_t index);
    size_t indexOf(const std::string& name) const;  // throws listing the names
    void applySchedule();
    void readInput(float dt);
    void renderFrame();
    void saveScreenshot(const Image& image, const std::string& path);
    void updateFps();
    // EditorPanels.cpp
    void drawPanels();
    void drawStatus();
    void drawGraphPanel();
    void drawProfilerPanel();
    void drawCameraPanel();
    void drawScenePanel();

    EditorOptions mOptions;
    std::vector<Slot> mSlots;
    size_t mActive = 0;
    GLFWwindow* mWindow = nullptr;
    gpu::DevicePtr mDevice;
    std::unique_ptr<gpu::Presenter> mPresenter;
    std::unique_ptr<gpu::ImGuiRenderer> mImGui;
    Profiler mProfiler;
    std::unique_ptr<ScopeTimer> mTimer;
    CameraController mCamera;
    CameraState mDefaultCamera;
    std::unique_ptr<Scene> mScene;
    bool mSceneEdited = false;     // a material was edited in the Scene panel
    bool mUseSceneCamera = false;  // follow the scene's keyframes instead of the interactive camera

    uint64_t mFrame = 0;            // frames presented (what the schedule counts)
    uint64_t mRendererFrame = 0;    // frames the selected renderer rendered since it was selected
    uint64_t mRenderedTotal = 0;    // frames rendered by any renderer
    uint64_t mAnimationFrames = 0;  // animation instant of the last render, in 1/60 s steps (frozen while paused)
    bool mPaused = false;
    bool mStep = false;
    bool mNeedsRender = true;  // after a switch or resize, render even while paused
    bool mCameraChanged = true;
    bool mCameraCut = false;  // the camera jumped (Reset, the keyframes toggled): history restarts
    SceneCutDetector mSceneCuts;
    std::optional<size_t> mPendingSelect;
    std::vector<std::string> mPendingScreenshots;  // UI / F12 requests for the next frame
    std::shared_ptr<gpu::Texture> mDisplay;        // last rendered output (shown again while paused)
    std::string mLastMessage;                      // shown in the status line (screenshot written, ...)

    // Input state.
    double mLastCursorX = 0.0, mLastCursorY = 0.0;
    bool mHaveCursor = false;
    float mScroll = 0.f;  // accumulated by the GLFW scroll callback
    bool mKeyWasDown[512] = {};
    bool keyPressed(int key);  // edge-triggered

    // Frames per second over the last half second.
    std::chrono::steady_clock::time_point mFpsStart;
    uint64_t mFpsFrames = 0;
    double mFps = 0.0;
    std::chrono::steady_clock::time_point mLastFrameTime;
    std::chrono::steady_clock::time_point mCpuFrameStart;

    friend void scrollCallback(GLFWwindow* window, double dx, double dy);
};

}  // namespace ghost::editor
