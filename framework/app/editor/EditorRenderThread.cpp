// EditorRenderThread: the editor's renderer on its own thread and device (see Editor.h), the render scale that
// keeps a frame near kTargetFrameMs, and the frame-time record (--frame-times).
//
// Why a second device: lavapipe 22.3 offers one queue family with one queue, and one queue runs submissions in
// order, so a window frame submitted behind a 100 ms graph frame waits 100 ms. A second VkDevice has its own
// queue and driver threads. The thread lowers its scheduling priority before it creates the device, so the
// driver's worker threads it starts inherit it and the window's threads win the CPU when both want it. The finished
// image crosses to the window's device through host memory (a readback here, an upload there): at the render
// sizes this picks that is a few hundred kilobytes a frame.
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include <nlohmann/json.hpp>

#include "core/File.h"
#include "core/Log.h"
#include "core/Profiler.h"
#include "editor/Editor.h"
#include "gpu/Presenter.h"
#include "scene/Scene.h"

namespace ghost::editor {

namespace {

constexpr double kTargetFrameMs = 100.0;   // what the automatic render scale aims a graph frame at
constexpr float kMinRenderScale = 1.f / 32.f;
constexpr int kMaxScaleAdjustments = 6;
constexpr int kRenderThreadNice = 10;      // the render thread's (and its driver threads') scheduling priority

double percentile(std::vector<double> v, double q) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, size_t(q * double(v.size() - 1) + 0.5))];
}

}  // namespace

void Editor::startRenderThread() {
    // A frame on a CPU device costs about 64 times more than on a GPU: start at 1/8 of the window's width and
    // height there, and let the measured frame time correct it.
    mAutoScale = mOptions.renderScale <= 0.f;
    mRenderScale = mAutoScale ? (mDevice->info().type == gpu::DeviceType::Cpu ? 0.125f : 1.f) : mOptions.renderScale;
    mRenderThread = std::thread([this] { renderLoop(); });
}

void Editor::stopRenderThread() {
    if (!mRenderThread.joinable()) return;
    {
        std::lock_guard lock(mRenderMutex);
        mStopRender = true;
    }
    mRenderWake.notify_all();
    mRenderThread.join();
}

bool Editor::wantsRender() const {
    if (!mRenderReady) return false;
    if (mPendingSelect || mActive == kNone) return true;
    const Slot& slot = mSlots[mActive];
    const auto [w, h] = renderSize();
    return !mPaused || mStep || mNeedsRender || !mDisplay || slot.width != w || slot.height != h;
}

std::pair<uint32_t, uint32_t> Editor::renderSize() const {
    auto scaled = [&](uint32_t n) { return std::max(1u, uint32_t(std::lround(double(n) * mRenderScale))); };
    return {scaled(mWindowWidth), scaled(mWindowHeight)};
}

void Editor::adjustRenderScale(double frameMs) {
    // The first frame at a size pays for allocation (and, once, for the driver compiling kernels at their first
    // dispatch): only later frames say what a frame costs.
    if (!mAutoScale || mScaleSettled || mFramesAtSize < 2) return;
    const double ratio = frameMs / kTargetFrameMs;
    if (ratio > 0.6 && ratio < 1.6) {
        mScaleSettled = true;
        return;
    }
    // Cost goes with the pixel count, the square of the scale.
    const float next = std::clamp(float(mRenderScale / std::sqrt(ratio)), kMinRenderScale, 1.f);
    if (std::abs(next - mRenderScale) < 1e-4f || ++mScaleAdjustments > kMaxScaleAdjustments) {
        mScaleSettled = true;
        return;
    }
    mRenderScale = next;
}

void Editor::renderLoop() {
    try {
        ::setpriority(PRIO_PROCESS, pid_t(::syscall(SYS_gettid)), kRenderThreadNice);
        gpu::DeviceDesc dd;
        dd.nameFilter = mDevice->info().name;
        dd.validation = mOptions.validation;
        dd.quiet = true;
        gpu::DevicePtr device = gpu::Device::create(dd);
        {
            std::lock_guard lock(mRenderMutex);
            mRenderDevice = device;
            loadScene(device);
            mCamera.set(mDefaultCamera);
            mRenderReady = true;
        }
        log::info("render thread: its own ", device->info().name, " device, render scale ",
                  mAutoScale ? "automatic (about 100 ms a frame)" : std::to_string(mRenderScale));
        auto cmd = device->createCommandList("editor.render");
        gpu::BufferPtr readback;
        std::unique_lock<std::timed_mutex> lock(mRenderMutex);
        while (true) {
            mRenderWake.wait(lock, [&] { return mStopRender || wantsRender(); });
            if (mStopRender) break;
            const auto t0 = std::chrono::steady_clock::now();
            cmd->reset();
            applySelection();
            renderGraphFrame(*cmd);
            gpu::TexturePtr display = mDisplay;
            if (!readback || readback->size() != display->sizeBytes())
                readback = device->createBuffer({display->sizeBytes(), gpu::MemoryType::Readback, "editor.readback"});
            cmd->copyTextureToBuffer(*display, *readback);
            cmd->hostReadBarrier(*readback);
            device->submit(*cmd);
            lock.unlock();  // the window may use the shared state while the device runs the frame
            cmd->wait();
            const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
            {
                std::lock_guard imageLock(mImageMutex);
                const auto* bytes = static_cast<const uint8_t*>(readback->mapped());
                mPublished.bytes.assign(bytes, bytes + display->sizeBytes());
                mPublished.width = display->width();
                mPublished.height = display->height();
                mPublished.format = int(display->format());
                mPublished.serial++;
            }
            lock.lock();
            mRenderFrameMs.push_back(ms);
            mRenderedFinished++;
            adjustRenderScale(ms);
        }
        lock.unlock();
        device->waitIdle();
    } catch (const std::exception& e) {
        std::lock_guard lock(mRenderMutex);
        mRenderError = e.what();
        log::error("render thread: ", e.what());
    }
}

void Editor::showLatestImage(gpu::CommandList& cmd) {
    if (!mShown) {  // black until the first frame arrives
        mShown = mDevice->createTexture({gpu::TextureType::Texture2D, 8, 8, 1, gpu::Format::RGBA8Unorm, "editor.shown"});
        cmd.clearTexture(*mShown, {0.f, 0.f, 0.f, 1.f});
    }
    PublishedImage image;
    {
        std::lock_guard lock(mImageMutex);
        if (mPublished.serial == mShownSerial) return;
        image = mPublished;
    }
    mShownSerial = image.serial;
    const auto format = gpu::Format(image.format);
    if (mShown->width() != image.width || mShown->height() != image.height || mShown->format() != format)
        mShown = mDevice->createTexture(
            {gpu::TextureType::Texture2D, image.width, image.height, 1, format, "editor.shown"});
    cmd.uploadTexture(*mShown, image.bytes.data(), image.bytes.size());
}

// The window's frame intervals and the renderer's frame times, with their distribution.
void Editor::writeFrameTimes() const {
    auto summary = [](const std::vector<double>& v) {
        return nlohmann::json{{"count", v.size()},         {"median", percentile(v, 0.5)},
                              {"p90", percentile(v, 0.9)}, {"p95", percentile(v, 0.95)},
                              {"p99", percentile(v, 0.99)}, {"max", v.empty() ? 0.0 : *std::max_element(v.begin(), v.end())}};
    };
    const auto [w, h] = renderSize();
    nlohmann::json j = {{"window", {mWindowWidth, mWindowHeight}},
                        {"render_size", {w, h}},
                        {"render_scale", mRenderScale},
                        {"render_thread", async()},
                        {"ui_frame_ms", mUiFrameMs},
                        {"ui", summary(mUiFrameMs)},
                        {"ui_wait_ms", mUiWaitMs},
                        {"ui_wait", summary(mUiWaitMs)},
                        {"render_frame_ms", mRenderFrameMs},
                        {"render", summary(mRenderFrameMs)}};
    writeTextFile(mOptions.frameTimesPath, j.dump(1) + "\n");
    std::printf("ghost-editor: window frames: median %.1f ms, p95 %.1f ms, max %.1f ms over %zu (waiting: median "
                "%.1f ms, max %.1f ms); renderer: %zu frames, median %.1f ms at %ux%u (scale %.3f)\n",
                percentile(mUiFrameMs, 0.5), percentile(mUiFrameMs, 0.95), j["ui"]["max"].get<double>(),
                mUiFrameMs.size(), percentile(mUiWaitMs, 0.5), j["ui_wait"]["max"].get<double>(), mRenderFrameMs.size(),
                percentile(mRenderFrameMs, 0.5), w, h, mRenderScale);
}

}  // namespace ghost::editor
