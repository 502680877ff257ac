// EditorPanels: the editor's ImGui panels: status line, graph selector with pause / step / screenshot and the
// graph's own UI, profiler (per-scope GPU ms from the ghost::Profiler the timers feed), camera.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "editor/Editor.h"
#include "editor/ImGuiUi.h"
#include "editor/ScopeTimer.h"
#include "gpu/Presenter.h"
#include "scene/Scene.h"

namespace ghost::editor {

namespace {

constexpr size_t kAverageFrames = 60;   // moving average window
constexpr size_t kHistoryFrames = 240;  // plot length

// "/frame/<graph>/<scope>/gpu_time" -> "<graph>/<scope> (gpu)" for display.
std::string shortEventName(const std::string& event) {
    std::string s = event;
    if (s.rfind("/frame/", 0) == 0) s = s.substr(7);
    for (const char* suffix : {"/gpu_time", "/cpu_time"}) {
        const std::string suf = suffix;
        if (s.size() > suf.size() && s.compare(s.size() - suf.size(), suf.size(), suf) == 0)
            return s.substr(0, s.size() - suf.size()) + (suf == "/gpu_time" ? " (gpu)" : " (cpu)");
    }
    if (s == "cpu_time") return "cpu";
    return s;
}

// Default panel placement: the graph panel on the left, the profiler on the right, the camera below the graph
// panel; in a small window (under 640 pixels wide) they start collapsed so the image stays visible.
struct PanelLayout {
    float width, top;
    bool collapsed;
};
PanelLayout panelLayout(uint32_t windowWidth) {
    return {std::min(320.f, float(windowWidth) * 0.5f - 6.f), 34.f, windowWidth < 640};
}

// The status line's window at the top-left (pair with ImGui::End()).
bool beginStatusLine() {
    ImGui::SetNextWindowPos(ImVec2(4, 4), ImGuiCond_Always);
    ImGui::SetNextWindowBgAlpha(0.75f);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                   ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoMove;
    return ImGui::Begin("##status", nullptr, flags);
}

}  // namespace

void Editor::drawPanels() {
    if (mActive == kNone) {  // the render thread has not selected a graph yet
        drawBusyStatus();
        return;
    }
    drawStatus();
    drawGraphPanel();
    drawProfilerPanel();
    drawCameraPanel();
    drawScenePanel();
}

void Editor::drawStatus() {
    if (beginStatusLine()) {
        // The device's short name ("llvmpipe (LLVM ...)" -> "llvmpipe"); the full one in the tooltip.
        const std::string& device = mDevice->info().name;
        const std::string shortDevice = device.substr(0, device.find(" ("));
        const Slot& slot = mSlots[mActive];
        const double renderMs = mRenderFrameMs.empty() ? 0.0 : mRenderFrameMs.back();
        ImGui::Text("%s | %ux%u | frame %llu (%llu) | %.1f fps | %s%s", shortDevice.c_str(), mPresenter->width(),
                    mPresenter->height(), static_cast<unsigned long long>(mFrame),
                    static_cast<unsigned long long>(mRendererFrame), mFps, slot.entry.name.c_str(),
                    mPaused ? " | PAUSED" : "");
        if (async())
            ImGui::Text("render %ux%u (scale %.3f%s) | %.0f ms a frame | %llu accumulated", slot.width, slot.height,
                        double(mRenderScale), mAutoScale ? ", auto" : "", renderMs,
                        static_cast<unsigned long long>(mRendererFrame));
        if (ImGui::IsWindowHovered())
            ImGui::SetTooltip("%s\nframe: presented (rendered by this graph)\npresent mode %s%s",
                              mDevice->info().summary().c_str(), mPresenter->presentModeName(),
                              async() ? "\nthe graph renders on its own thread and device" : "");
        if (!mLastMessage.empty()) ImGui::TextUnformatted(mLastMessage.c_str());
        const std::string error = mSlots[mActive].renderer->lastError();
        if (!error.empty()) {
            // The first line (e.g. "pass 'X': shader 'Y' failed to compile:") and the first diagnostic.
            ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.f, 0.35f, 0.3f, 1.f));
            ImGui::TextUnformatted(error.substr(0, error.find('\n', error.find('\n') + 1)).c_str());
            ImGui::PopStyleColor();
        }
    }
    ImGui::End();
}

void Editor::drawGraphPanel() {
    const PanelLayout layout = panelLayout(mPresenter->width());
    ImGui::SetNextWindowPos(ImVec2(4, layout.top), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(layout.width, 200), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowCollapsed(layout.collapsed, ImGuiCond_FirstUseEver);
    if (ImGui::Begin("Graph")) {
        const std::string& current = mSlots[mActive].entry.name;
        if (ImGui::BeginCombo("graph", current.c_str())) {
            for (size_t i = 0; i < mSlots.size(); ++i) {
                const bool selected = i == mActive;
                if (ImGui::Selectable(mSlots[i].entry.name.c_str(), selected) && !selected) mPendingSelect = i;
                if (ImGui::IsItemHovered() && !mSlots[i].entry.description.empty())
                    ImGui::SetTooltip("%s", mSlots[i].entry.description.c_str());
                if (selected) ImGui::SetItemDefaultFocus();
            }
            ImGui::EndCombo();
        }
        if (ImGui::Button(mPaused ? "Resume (P)" : "Pause (P)")) mPaused = !mPaused;
        ImGui::SameLine();
        if (ImGui::Button("Step (N)")) {
            mPaused = true;
            mStep = true;
        }
        ImGui::SameLine();
        if (ImGui::Button("Screenshot (F12)"))
            mPendingScreenshots.push_back(
                (std::filesystem::path(mOptions.screenshotDir) / ("ghost-editor-" + std::to_string(mFrame) + ".png"))
                    .string());
        drawRenderScale();
        ImGui::Separator();
        ImGuiUi ui;
        mSlots[mActive].renderer->renderUI(ui);
    }
    ImGui::End();
}

// The render resolution as a fraction of the window's, automatic (about 100 ms a frame) or fixed here.
void Editor::drawRenderScale() {
    if (ImGui::SliderFloat("render scale", &mRenderScale, 1.f / 32.f, 1.f, "%.3f", ImGuiSliderFlags_Logarithmic))
        mAutoScale = false;
    if (async() && ImGui::Checkbox("auto scale (about 100 ms a frame)", &mAutoScale) && mAutoScale) {
        mScaleSettled = false;
        mScaleAdjustments = 0;
    }
}

// While the render thread records or compiles, the window shows the last image and this line alone.
void Editor::drawBusyStatus() {
    if (beginStatusLine())
        ImGui::Text("%ux%u | frame %llu | %.1f fps | %s", mPresenter->width(), mPresenter->height(),
                    static_cast<unsigned long long>(mFrame), mFps,
                    mRenderReady ? "the renderer is busy (compiling kernels or the graph)..."
                                 : "starting the renderer (device, scene)...");
    ImGui::End();
}

void Editor::drawProfilerPanel() {
    const PanelLayout layout = panelLayout(mPresenter->width());
    ImGui::SetNextWindowPos(ImVec2(float(mPresenter->width()) - layout.width - 4.f, layout.top),
                            ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(layout.width, 300), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowCollapsed(layout.collapsed, ImGuiCond_FirstUseEver);
    if (ImGui::Begin("Profiler")) {
        static bool showPlots = true;
        ImGui::Checkbox("history plots", &showPlots);
        ImGui::SameLine();
        ImGui::TextDisabled("(ms: last / mean of %zu)", kAverageFrames);
        for (const auto& event : mProfiler.eventNames()) {
            const auto values = mProfiler.recentValues(event, kHistoryFrames);
            if (values.empty()) continue;
            const double mean = mProfiler.recentMean(event, kAverageFrames);
            const std::string label = shortEventName(event);
            ImGui::Text("%s: %.3f / %.3f", label.c_str(), double(values.back()), mean);
            if (showPlots) {
                float maxValue = 0.f;
                for (float v : values) maxValue = std::max(maxValue, v);
                ImGui::PushID(event.c_str());
                ImGui::PlotLines("##history", values.data(), int(values.size()), 0, nullptr, 0.f,
                                 std::max(maxValue * 1.1f, 1e-3f),
                                 ImVec2(ImGui::GetContentRegionAvail().x, 32.f));  // 1.86: no negative widths
                ImGui::PopID();
            }
        }
        if (!mTimer->supported()) ImGui::TextDisabled("GPU timestamps are not supported on this device");
    }
    ImGui::End();
}

void Editor::drawCameraPanel() {
    const PanelLayout layout = panelLayout(mPresenter->width());
    ImGui::SetNextWindowPos(ImVec2(4, layout.top + (layout.collapsed ? 24.f : 210.f)), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(layout.width, 170), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowCollapsed(true, ImGuiCond_FirstUseEver);
    if (ImGui::Begin("Camera")) {
        CameraState cam = mCamera.camera();
        bool changed = false;
        changed |= ImGui::DragFloat3("position", cam.position.data(), 0.01f);
        changed |= ImGui::DragFloat3("target", cam.target.data(), 0.01f);
        changed |= ImGui::SliderFloat("fov y", &cam.fovYDegrees, 10.f, 120.f, "%.1f deg");
        ImGui::SliderFloat("move speed", &mCamera.moveSpeed, 0.1f, 20.f, "%.2f", ImGuiSliderFlags_Logarithmic);
        if (ImGui::Button("Reset")) {
            cam = mDefaultCamera;
            changed = mCameraCut = true;  // a jump, not a motion: temporal history restarts
        }
        if (changed) {
            mCamera.set(cam);
            mCameraChanged = true;
        }
        ImGui::TextDisabled("left-drag orbit, right-drag look, wheel dolly, WASD/QE fly");
    }
    ImGui::End();
}

// Scene: what is loaded, whether the camera follows the scene's keyframes, and each volume's material.
void Editor::drawScenePanel() {
    if (!mScene) return;
    const PanelLayout layout = panelLayout(mPresenter->width());
    ImGui::SetNextWindowPos(ImVec2(4, layout.top + (layout.collapsed ? 48.f : 390.f)), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(layout.width, 260), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowCollapsed(true, ImGuiCond_FirstUseEver);
    if (ImGui::Begin("Scene")) {
        ImGui::TextWrapped("%s", mOptions.sceneFile.c_str());
        ImGui::Text("%zu volumes, %zu triangles, %zu lights", mScene->volumes().size(),
                    mScene->mesh().indices.size() / 3, mScene->lights().size());
        if (mScene->camera().animated() && ImGui::Checkbox("camera follows the scene's keyframes", &mUseSceneCamera))
            mCameraChanged = mCameraCut = true;
        for (size_t i = 0; i < mScene->volumes().size(); ++i) {
            VolumeDesc& d = mScene->volumes()[i].editableDesc();
            ImGui::PushID(int(i));
            ImGui::Separator();
            ImGui::Text("%s%s", d.name.c_str(), mScene->volumes()[i].animated() ? " (animated)" : "");
            bool edited = false;
            edited |= ImGui::SliderFloat("density scale", &d.densityScale, 0.01f, 1000.f, "%.3f",
                                         ImGuiSliderFlags_Logarithmic);
            edited |= ImGui::ColorEdit3("albedo", &d.albedo.x);
            edited |= ImGui::SliderFloat("anisotropy g", &d.anisotropy, -0.99f, 0.99f, "%.2f");
            edited |= ImGui::SliderFloat("emission scale", &d.emissionScale, 0.f, 100.f, "%.3f",
                                         ImGuiSliderFlags_Logarithmic);
            if (edited) mSceneEdited = true;
            ImGui::PopID();
        }
    }
    ImGui::End();
}

}  // namespace ghost::editor
