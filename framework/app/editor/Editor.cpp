// Editor: window, device, presenter, main loop and automation (see Editor.h; the panels are in EditorPanels.cpp).
#include "editor/Editor.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "core/Image.h"
#include "core/Log.h"
#include "editor/ScopeTimer.h"
#include "gpu/ImGuiRenderer.h"
#include "gpu/Presenter.h"
#include "scene/Scene.h"
#include "scene/SceneGpu.h"

namespace ghost::editor {

namespace fs = std::filesystem;

namespace {

constexpr double kAnimationStep = 1.0 / 60.0;  // seconds of animation per rendered frame
constexpr int kUiLockWaitMs = 15;               // the longest the window waits for the render thread's lock

void glfwErrorCallback(int code, const char* message) {
    log::error("GLFW error ", code, ": ", message);
}

double msSince(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

void scrollCallback(GLFWwindow* window, double dx, double dy);

void scrollCallback(GLFWwindow* window, double, double dy) {
    if (auto* editor = static_cast<Editor*>(glfwGetWindowUserPointer(window))) editor->mScroll += float(dy);
}

Editor::Editor(const EditorOptions& options, std::vector<RendererEntry> renderers) : mOptions(options) {
    if (renderers.empty()) fail("no graphs to show");
    for (auto& r : renderers) mSlots.push_back({std::move(r), nullptr});
    for (const auto& s : mOptions.switches) indexOf(s.graph);  // unknown names fail before a window opens
    mActive = kNone;
    mPaused = mOptions.paused;

    glfwSetErrorCallback(&glfwErrorCallback);
    if (!glfwInit()) {
        const char* display = std::getenv("DISPLAY");
        fail("cannot open a window: GLFW failed to initialize (DISPLAY is ",
             display ? "'" + std::string(display) + "'" : "unset",
             "); for a virtual display run under xvfb-run -a -s \"-screen 0 1280x800x24\"");
    }
    if (!glfwVulkanSupported()) fail("GLFW finds no Vulkan loader able to present to a window");
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    mWindow = glfwCreateWindow(int(mOptions.resolution.width), int(mOptions.resolution.height), "ghost-editor", nullptr,
                               nullptr);
    if (!mWindow)
        fail("cannot create a ", mOptions.resolution.width, "x", mOptions.resolution.height,
             " window (see the GLFW error above)");
    glfwSetWindowUserPointer(mWindow, this);
    glfwSetScrollCallback(mWindow, &scrollCallback);  // before ImGui, which chains to it

    createDeviceAndPresenter();
    if (!mOptions.noUi) mImGui = std::make_unique<gpu::ImGuiRenderer>(mDevice, *mPresenter, mWindow);
    mTimer = std::make_unique<ScopeTimer>(mDevice, mProfiler);
    mWindowWidth = mPresenter->width();
    mWindowHeight = mPresenter->height();
    mProfiler.setMetadata("device", mDevice->info().name);
    mProfiler.setRetainedFrames(4096);  // an interactive session runs for hours
    mProfiler.setTraceEnabled(false);
    mCamera.set(mDefaultCamera);
    log::info("window: ", mPresenter->width(), "x", mPresenter->height(), " ", mPresenter->formatName(),
              ", present mode ", mPresenter->presentModeName(), mImGui ? "" : ", no UI");
    if (mOptions.syncImplied)
        log::info("scripted actions at frame numbers: rendering every frame in the window's loop (--sync implied)");
    if (async()) {
        startRenderThread();  // makes its device and loads the scene there
    } else {
        mRenderDevice = mDevice;
        mRenderScale = mOptions.renderScale > 0.f ? mOptions.renderScale : 1.f;
        loadScene(mDevice);
        mCamera.set(mDefaultCamera);
        mRenderReady = true;
    }
}

// The device must be able to present to this window. Without --device (or GHOST_DEVICE), a device that cannot
// (e.g. a headless GPU under a virtual X server) gives way to the next device present that can.
void Editor::createDeviceAndPresenter() {
    gpu::DeviceDesc dd;
    dd.validation = mOptions.validation;
    dd.instanceExtensions = gpu::Presenter::requiredInstanceExtensions();
    dd.presentation = true;
    std::vector<std::string> candidates{mOptions.device};
    const bool chosen = !mOptions.device.empty() || std::getenv("GHOST_DEVICE");
    if (!chosen)
        for (const auto& d : gpu::Device::listDevices()) candidates.push_back(d.substr(0, d.rfind(" [")));
    std::string firstError;
    for (const auto& name : candidates) {
        try {
            dd.nameFilter = name;
            mDevice = gpu::Device::create(dd);
            mPresenter =
                std::make_unique<gpu::Presenter>(mDevice, mWindow, gpu::PresenterDesc{.vsync = !mOptions.noVsync});
            return;
        } catch (const Error& e) {
            mPresenter.reset();
            mDevice.reset();
            if (chosen) throw;
            if (firstError.empty()) firstError = e.what();
            log::warn("device '", name.empty() ? "(default)" : name, "' cannot show the window: ", e.what());
        }
    }
    fail("no Vulkan device can present to the window: ", firstError);
}

void Editor::loadScene(const gpu::DevicePtr& device) {
    if (mOptions.sceneFile.empty()) return;
    SceneLoadOptions lo;
    lo.volume.maxGridBytes = device->info().maxStorageBufferRange;
    mScene = Scene::load(mOptions.sceneFile, lo);
    mScene->camera().setResolution(mWindowWidth, mWindowHeight);
    SceneGpu::attach(device, *mScene);
    // The interactive camera starts where the scene's camera is at time 0.
    const ghost::CameraState c = mScene->camera().stateAt(0.0);
    mDefaultCamera.position = {c.position.x, c.position.y, c.position.z};
    mDefaultCamera.target = {c.target.x, c.target.y, c.target.z};
    mDefaultCamera.up = {c.up.x, c.up.y, c.up.z};
    mDefaultCamera.fovYDegrees = c.fovY;
    mUseSceneCamera = mScene->camera().animated();
    mProfiler.setMetadata("scene", mOptions.sceneFile);
    log::info("scene: ", mOptions.sceneFile, " (", mScene->volumes().size(), " volumes, ",
              mScene->mesh().indices.size() / 3, " triangles, ", mScene->lights().size(), " lights)");
}

void Editor::updateScene(FrameContext& ctx, uint32_t width, uint32_t height) {
    if (!mScene) return;
    const double time = ctx.timeSeconds;
    Camera& camera = mScene->camera();
    camera.setResolution(width, height);
    if (mUseSceneCamera) {
        camera.setOverride(std::nullopt);
    } else {
        const CameraState& c = mCamera.camera();
        camera.setOverride(ghost::CameraState{{c.position[0], c.position[1], c.position[2]},
                                              {c.target[0], c.target[1], c.target[2]},
                                              {c.up[0], c.up[1], c.up[2]},
                                              c.fovYDegrees});
    }
    SceneChanges changes = mScene->update(time, uint32_t(mRendererFrame));
    changes.volumeParams = mSceneEdited;
    mScene->gpu()->update(changes);
    ctx.sceneChanged = !changes.volumes.empty();
    ctx.cameraChanged |= mUseSceneCamera && camera.animated();
    ctx.cut |= mSceneEdited;
    ctx.cut |= mSceneCuts.update(*mScene);
    mSceneEdited = false;
}

Editor::~Editor() {
    stopRenderThread();
    if (mRenderDevice) mRenderDevice->waitIdle();
    if (mDevice) mDevice->waitIdle();
    mDisplay.reset();
    for (auto& s : mSlots) s.renderer.reset();
    mScene.reset();
    mRenderDevice.reset();
    mShown.reset();
    mTimer.reset();
    mImGui.reset();
    mPresenter.reset();
    mDevice.reset();
    if (mWindow) glfwDestroyWindow(mWindow);
    glfwTerminate();
}

size_t Editor::indexOf(const std::string& name) const {
    for (size_t i = 0; i < mSlots.size(); ++i)
        if (mSlots[i].entry.name == name) return i;
    std::string names;
    for (const auto& s : mSlots) names += (names.empty() ? "" : ", ") + s.entry.name;
    fail("unknown graph '", name, "' (graphs: ", names, ")");
}

// Makes a renderer the selected one: a fresh timer scope set and profile, the renderer told to reset.
void Editor::select(size_t index) {
    if (index == mActive) return;
    if (mActive != kNone) mSlots[mActive].renderer->finish();  // its late timings land before the clear
    if (!async()) mTimer->reset();  // with a render thread the window's timer holds the window's scopes only
    mProfiler.clear();
    mScaleSettled = false;  // a new graph, a new cost per pixel
    mScaleAdjustments = 0;
    Slot& slot = mSlots[index];
    if (!slot.renderer) {
        slot.renderer = slot.entry.create(mRenderDevice, mScene.get());
        if (!slot.renderer) fail("graph '", slot.entry.name, "': its factory returned nothing");
    }
    slot.renderer->activate();
    mActive = index;
    mRendererFrame = 0;
    mNeedsRender = true;
    mCameraChanged = true;
    mProfiler.setMetadata("graph", slot.entry.name);
    log::info("graph: ", slot.entry.name, " (frame ", mFrame, ")");
}

bool Editor::keyPressed(int key) {
    const bool down = glfwGetKey(mWindow, key) == GLFW_PRESS;
    const bool pressed = down && !mKeyWasDown[key];
    mKeyWasDown[key] = down;
    return pressed;
}

void Editor::readInput(float dt) {
    const bool mouseFree = !mImGui || !mImGui->wantsMouse();
    const bool keysFree = !mImGui || !mImGui->wantsKeyboard();
    double x = 0, y = 0;
    glfwGetCursorPos(mWindow, &x, &y);
    CameraInput in;
    if (mHaveCursor && mouseFree) {
        in.mouseDx = float(x - mLastCursorX);
        in.mouseDy = float(y - mLastCursorY);
        in.orbitDrag = glfwGetMouseButton(mWindow, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
        in.lookDrag = glfwGetMouseButton(mWindow, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
        in.scroll = mScroll;
    }
    mLastCursorX = x;
    mLastCursorY = y;
    mHaveCursor = true;
    mScroll = 0.f;
    if (keysFree) {
        auto held = [&](int key) { return glfwGetKey(mWindow, key) == GLFW_PRESS; };
        in.forward = held(GLFW_KEY_W);
        in.back = held(GLFW_KEY_S);
        in.left = held(GLFW_KEY_A);
        in.right = held(GLFW_KEY_D);
        in.down = held(GLFW_KEY_Q);
        in.up = held(GLFW_KEY_E);
        in.fast = held(GLFW_KEY_LEFT_SHIFT) || held(GLFW_KEY_RIGHT_SHIFT);
        if (keyPressed(GLFW_KEY_P)) mPaused = !mPaused;
        if (keyPressed(GLFW_KEY_N)) {
            mPaused = true;
            mStep = true;
        }
        if (keyPressed(GLFW_KEY_F12))
            mPendingScreenshots.push_back(
                (fs::path(mOptions.screenshotDir) / ("ghost-editor-" + std::to_string(mFrame) + ".png")).string());
        if (keyPressed(GLFW_KEY_F5) && mActive != kNone) mSlots[mActive].renderer->reload();
        if (keyPressed(GLFW_KEY_ESCAPE)) glfwSetWindowShouldClose(mWindow, GLFW_TRUE);
    }
    if (mCamera.update(in, dt)) mCameraChanged = true;
}

bool Editor::isScriptedScreenshot(const std::string& path) const {
    if (path == mOptions.finalScreenshot) return true;
    for (const auto& s : mOptions.screenshots)
        if (s.path == path) return true;
    return false;
}

void Editor::saveScreenshot(const Image& image, const std::string& path) {
    try {
        writePng(path, image);
    } catch (const Error& e) {
        // F12 or the button: the status line says why and the session goes on; a scripted one fails the run.
        mLastMessage = std::string("screenshot failed: ") + e.what();
        log::error(mLastMessage);
        if (isScriptedScreenshot(path) && mActionError.empty()) mActionError = e.what();
        return;
    }
    mLastMessage = "saved " + path;
    log::info("screenshot: frame ", mFrame, " -> ", path, " (", image.width, "x", image.height, ")");
}

void Editor::updateFps() {
    mFpsFrames++;
    const double ms = msSince(mFpsStart);
    if (ms >= 500.0) {
        mFps = mFpsFrames * 1000.0 / ms;
        mFpsFrames = 0;
        mFpsStart = std::chrono::steady_clock::now();
    }
}

// The graph's side of a frame; the renderers' state is the caller's (the render thread holds mRenderMutex).
void Editor::applySelection() {
    if (mPendingSelect) select(*mPendingSelect);
    mPendingSelect.reset();
    if (mActive == kNone) select(0);
}

void Editor::renderGraphFrame(gpu::CommandList& cmd) {
    Slot& slot = mSlots[mActive];
    const auto [w, h] = renderSize();
    if (slot.width != w || slot.height != h) {
        mRenderDevice->waitIdle();  // renderers may free what earlier frames still use
        slot.renderer->resize(w, h);
        slot.width = w;
        slot.height = h;
        mNeedsRender = true;
        mFramesAtSize = 0;
    }
    if (!mPaused || mStep || mNeedsRender || !mDisplay) {
        // Time stands still while paused; a switch or resize then renders the same instant again.
        if ((!mPaused || mStep) && mRenderedTotal > 0) mAnimationFrames++;
        FrameContext ctx;
        ctx.frameIndex = mRendererFrame;
        ctx.editorFrame = mFrame;
        ctx.timeSeconds = double(mAnimationFrames) * kAnimationStep;
        ctx.camera = mCamera.camera();
        ctx.cameraChanged = mCameraChanged;
        ctx.cut = mCameraCut;
        updateScene(ctx, w, h);
        ctx.timer = async() ? nullptr : mTimer.get();  // the window's timer lives on the window's device
        ctx.profiler = &mProfiler;
        if (!async()) mTimer->setPrefix("/frame/" + slot.entry.name + "/");
        mDisplay = slot.renderer->render(cmd, ctx);
        if (!mDisplay) fail("graph '", slot.entry.name, "' rendered no display texture");
        mRendererFrame++;
        mRenderedTotal++;
        mFramesAtSize++;
        mStep = mNeedsRender = mCameraChanged = mCameraCut = false;
    }
}

// One presented frame. The presenter's frame is open.
void Editor::renderFrame() {
    const auto start = std::chrono::steady_clock::now();
    if (mFrame > 0) mUiFrameMs.push_back(std::chrono::duration<double, std::milli>(start - mCpuFrameStart).count());
    mCpuFrameStart = start;
    const float dt = std::min(float(msSince(mLastFrameTime) * 1e-3), 0.1f);
    mLastFrameTime = mCpuFrameStart;
    gpu::CommandList& cmd = mPresenter->cmd();
    if (mImGui) mImGui->newFrame();

    // With a render thread, the shared state is ours only while it is not recording (or compiling).
    std::unique_lock<std::timed_mutex> lock(mRenderMutex, std::defer_lock);
    const auto lockStart = std::chrono::steady_clock::now();
    const bool shared = !async() || lock.try_lock_for(std::chrono::milliseconds(kUiLockWaitMs));
    double waitedMs = msSince(lockStart);  // for the renderer: its lock, or with --sync its whole frame
    if (shared) {
        if (!mRenderError.empty()) fail("render thread: ", mRenderError);
        if (mWindowWidth != mPresenter->width() || mWindowHeight != mPresenter->height()) {
            mWindowWidth = mPresenter->width();
            mWindowHeight = mPresenter->height();
            mScaleSettled = false;  // the window's size sets the render size: measure again
            mScaleAdjustments = 0;
        }
        // The schedule's events of every frame since the last one that had the lock (with --sync, this frame's).
        auto due = [&](uint64_t k) { return k >= mScheduleNext && k <= mFrame; };
        for (const auto& s : mOptions.switches)
            if (due(s.frame)) mPendingSelect = indexOf(s.graph);
        if (mOptions.pauseAt && due(*mOptions.pauseAt)) mPaused = true;
        // Graph selection: the schedule's, then the UI's request, then the default (first entry).
        if (!async()) applySelection();
        readInput(dt);
        for (uint64_t k : mOptions.reloads)
            if (due(k) && mActive != kNone) mSlots[mActive].renderer->reload();
        mScheduleNext = mFrame + 1;
    }
    mTimer->beginFrame(cmd, mFrame);
    if (!async()) {
        const auto renderStart = std::chrono::steady_clock::now();
        renderGraphFrame(cmd);
        waitedMs += msSince(renderStart);
    } else {
        showLatestImage(cmd);
    }

    mTimer->setPrefix("/frame/editor/");
    mTimer->begin(cmd, "present");
    mPresenter->drawTexture(async() ? *mShown : *mDisplay);
    if (mImGui) {
        if (shared) drawPanels();
        else drawBusyStatus();
        mImGui->render(cmd);
    }
    if (lock.owns_lock()) lock.unlock();
    mRenderWake.notify_one();
    mTimer->end(cmd, "present");
    mTimer->endFrame(cmd);

    std::vector<std::string> shots = std::move(mPendingScreenshots);
    mPendingScreenshots.clear();
    for (const auto& s : mOptions.screenshots)
        if (s.frame == mFrame) shots.push_back(s.path);
    if (!shots.empty()) mPresenter->requestScreenshot();
    mProfiler.record("/frame/editor/cpu_time", mFrame, msSince(mCpuFrameStart));
    const auto submitStart = std::chrono::steady_clock::now();
    auto image = mPresenter->endFrame();  // lavapipe runs the submission here, in the calling thread
    mUiWaitMs.push_back(waitedMs + (async() ? 0.0 : msSince(submitStart)));
    for (const auto& path : shots)
        if (image) saveScreenshot(*image, path);
        else if (isScriptedScreenshot(path) && mActionError.empty())
            mActionError = "screenshot '" + path + "' at frame " + std::to_string(mFrame) + ": the frame was not captured";
    mTimer->collect();
    mFrame++;
    updateFps();
}

int Editor::run() {
    const std::optional<uint64_t> last = mOptions.lastFrame();
    mFpsStart = mLastFrameTime = std::chrono::steady_clock::now();
    std::vector<ScheduledResize> resizes = mOptions.resizes;
    // --render-frames: the run ends once the renderer has finished that many frames; a --screenshot without
    // --frames or --exit is then taken of the next presented frame.
    auto rendererDone = [&] { return mOptions.renderFrames > 0 && mRenderedFinished >= mOptions.renderFrames; };
    bool finalShotPending = !last && !mOptions.finalScreenshot.empty();
    while (!glfwWindowShouldClose(mWindow) && !(last && mFrame > *last)) {
        if (rendererDone()) {
            if (finalShotPending) mPendingScreenshots.push_back(mOptions.finalScreenshot);
            else if (mPendingScreenshots.empty()) break;
            finalShotPending = false;
        }
        glfwPollEvents();
        // Resizes go in before the frame opens, so the presenter rebuilds the swapchain for it.
        for (auto it = resizes.begin(); it != resizes.end();)
            if (it->frame <= mFrame) {
                glfwSetWindowSize(mWindow, int(it->size.width), int(it->size.height));
                log::info("resize: ", it->size.width, "x", it->size.height, " (frame ", mFrame, ")");
                it = resizes.erase(it);
            } else {
                ++it;
            }
        if (!mPresenter->beginFrame()) {  // minimized, or the swapchain was out of date
            glfwWaitEventsTimeout(0.05);
            continue;
        }
        renderFrame();
    }
    stopRenderThread();
    if (!mRenderError.empty()) fail("render thread: ", mRenderError);
    mDevice->waitIdle();
    mTimer->flush();
    if (mActive != kNone) mSlots[mActive].renderer->finish();
    if (!mOptions.frameTimesPath.empty()) writeFrameTimes();
    if (!mActionError.empty()) fail(mActionError);
    // Every requested action happens, or the run fails saying why.
    if (mActive == kNone && !(mOptions.saveGraphPath.empty() && mOptions.saveOutputsDir.empty()))
        fail("option ", mOptions.saveGraphPath.empty() ? "--save-outputs" : "--save-graph",
             ": no graph was selected before the run ended, so nothing was saved (run more frames)");
    if (mActive != kNone) {
        if (!mOptions.saveGraphPath.empty()) mSlots[mActive].renderer->saveGraph(mOptions.saveGraphPath);
        if (!mOptions.saveOutputsDir.empty()) mSlots[mActive].renderer->saveOutputs(mOptions.saveOutputsDir);
    }
    if (!mOptions.profilePath.empty()) {
        mProfiler.setMetadata("resolution",
                              std::to_string(mPresenter->width()) + "x" + std::to_string(mPresenter->height()));
        mProfiler.writeCapture(mOptions.profilePath);
        log::info("profile: ", mProfiler.eventNames().size(), " events -> ", mOptions.profilePath);
    }
    std::printf("ghost-editor: %llu frames presented, %llu rendered, last graph '%s'\n",
                static_cast<unsigned long long>(mFrame), static_cast<unsigned long long>(mRenderedTotal),
                mActive == kNone ? "" : mSlots[mActive].entry.name.c_str());
    if (mDevice->validationEnabled()) {
        uint64_t n = mDevice->validationMessageCount();
        if (mRenderDevice && mRenderDevice != mDevice) n += mRenderDevice->validationMessageCount();
        std::printf("ghost-editor: validation messages: %llu\n", static_cast<unsigned long long>(n));
        if (n > 0) return 1;
    }
    // A graph that did not compile (a bad --set value, a broken edit) ends the session with an error.
    const std::string error = mActive == kNone ? "" : mSlots[mActive].renderer->lastError();
    if (!error.empty()) {
        std::fprintf(stderr, "ghost-editor: graph '%s' ended with an error: %s\n", mSlots[mActive].entry.name.c_str(),
                     error.c_str());
        return 1;
    }
    return 0;
}

}  // namespace ghost::editor
