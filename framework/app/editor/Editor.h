// Editor: ghost-editor's window and main loop. It opens a GLFW window, creates the device with presentation, a
// Presenter (swapchain) and an ImGuiRenderer (panels), and each frame: applies the automation schedule (graph
// switches, window resizes), reads camera input, lets the selected renderer record its frame, draws its display
// texture with the panels on top, presents, and saves screenshots. Renderers are registered as entries (name,
// description, factory) and instantiated the first time they are selected, like a lazily compiled graph.
//
// Panels: a status line (device, resolution, frame, fps, graph), "Graph" (selector, pause / step / screenshot,
// render scale, the renderer's own UI), "Profiler" (per-scope GPU ms: last, moving average, history plot), "Camera".
//
// Rendering runs on its own thread with its own device (EditorRenderThread.cpp), so the window never waits for
// a frame of the graph: lavapipe has one queue, and a second VkDevice is the only way to have its work run beside
// the window's. The render thread owns the renderers and the scene; it holds mRenderMutex while it records a frame
// (and compiles), not while the device runs it. The window thread takes the lock for at most kUiLockWaitMs to read
// input into the shared state and draw the panels; when it cannot (a compile), it draws the status line alone.
// Each finished frame is read back and published; the window shows the newest one, scaled to fit. The graph
// renders at mRenderScale times the window's size, chosen from the measured frame time (about 100 ms a frame)
// unless given. With --sync the window's loop renders one frame per presented frame on the window's device.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <thread>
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
    static constexpr size_t kNone = size_t(-1);  // no graph selected yet
    struct Slot {
        RendererEntry entry;
        std::unique_ptr<EditorRenderer> renderer;
        uint32_t width = 0, height = 0;  // size last passed to resize()
    };

    void createDeviceAndPresenter();
    void loadScene(const gpu::DevicePtr& device);
    // Moves the scene to this frame's time and camera; sets ctx.sceneChanged (a sequence advanced, an animated
    // camera moved) and ctx.cut (a material edit, a sequence looped back).
    void updateScene(FrameContext& ctx, uint32_t width, uint32_t height);
    // The graph's side of a frame, on whichever thread renders: the selection, the render size, the scene, the
    // renderer's frame into `cmd` (sets mDisplay).
    void renderGraphFrame(gpu::CommandList& cmd);
    // Applies a pending graph switch (the schedule's or the selector's), or selects the first graph.
    void applySelection();
    bool async() const { return !mOptions.syncRender; }
    void select(size_t index);
    size_t indexOf(const std::string& name) const;  // throws listing the names
    void applySchedule();
    void readInput(float dt);
    void renderFrame();
    // Writes a screenshot; a failure is shown in the status line, and fails the run (mActionError) when scripted.
    void saveScreenshot(const Image& image, const std::string& path);
    bool isScriptedScreenshot(const std::string& path) const;
    void updateFps();
    // EditorRenderThread.cpp
    void startRenderThread();
    void stopRenderThread();
    void renderLoop();
    bool wantsRender() const;
    // Uploads the render thread's newest image to the window's device (mShown), into the open frame.
    void showLatestImage(gpu::CommandList& cmd);
    // The render size for the window's size at the current scale.
    std::pair<uint32_t, uint32_t> renderSize() const;
    // Moves the automatic scale toward kTargetFrameMs from a finished frame's time.
    void adjustRenderScale(double frameMs);
    void writeFrameTimes() const;
    // EditorPanels.cpp
    void drawPanels();
    void drawStatus();
    void drawGraphPanel();
    void drawProfilerPanel();
    void drawCameraPanel();
    void drawScenePanel();
    void drawRenderScale();
    void drawBusyStatus();  // the status line alone, while the render thread holds the lock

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

    std::atomic<uint64_t> mFrame{0};  // frames presented (what the schedule counts)
    uint64_t mScheduleNext = 0;       // the first frame whose scheduled events are not applied yet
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
    std::shared_ptr<gpu::Texture> mDisplay;        // last rendered output (shown again while paused), render device
    std::string mLastMessage;                      // shown in the status line (screenshot written, ...)
    std::string mActionError;                      // the first scripted action that failed: the run's error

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
    std::vector<double> mUiFrameMs;  // intervals between the window's frames
    // What each window frame waited for the renderer: the render thread's lock, or with --sync recording the
    // graph's frame and the submission that runs it with the window's (lavapipe runs work at submission).
    std::vector<double> mUiWaitMs;

    // The render thread (async mode); everything above that the renderers touch is guarded by mRenderMutex.
    gpu::DevicePtr mRenderDevice;  // the window's device with --sync
    std::thread mRenderThread;
    std::timed_mutex mRenderMutex;
    std::condition_variable_any mRenderWake;
    bool mStopRender = false;
    std::atomic<bool> mRenderReady{false};  // device made and scene loaded
    std::string mRenderError;       // what ended the render thread
    uint32_t mWindowWidth = 0, mWindowHeight = 0;
    float mRenderScale = 1.f;
    bool mAutoScale = false;
    bool mScaleSettled = false;
    int mScaleAdjustments = 0;
    uint64_t mFramesAtSize = 0;     // frames rendered since the render size last changed
    std::vector<double> mRenderFrameMs;  // each finished frame: record, submit and the device's run
    std::atomic<uint64_t> mRenderedFinished{0};
    // The newest finished frame, read back for the window.
    struct PublishedImage {
        std::vector<uint8_t> bytes;
        uint32_t width = 0, height = 0;
        int format = 0;  // gpu::Format
        uint64_t serial = 0;
    };
    std::mutex mImageMutex;
    PublishedImage mPublished;
    uint64_t mShownSerial = 0;
    std::shared_ptr<gpu::Texture> mShown;  // the window's copy of it

    friend void scrollCallback(GLFWwindow* window, double dx, double dy);
};

}  // namespace ghost::editor
