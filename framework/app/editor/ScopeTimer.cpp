// ScopeTimer: GpuTimer scopes by name, results into the Profiler (see ScopeTimer.h).
#include "editor/ScopeTimer.h"

#include <cmath>

#include "core/Log.h"

namespace ghost::editor {

ScopeTimer::ScopeTimer(gpu::DevicePtr device, Profiler& profiler, uint32_t maxScopes)
    : mDevice(std::move(device)), mProfiler(profiler), mMaxScopes(maxScopes) {
    mTimer = std::make_unique<gpu::GpuTimer>(mDevice, mMaxScopes);
}

void ScopeTimer::beginFrame(gpu::CommandList& cmd, uint64_t editorFrame) {
    mEditorFrame[mTimer->framesBegun()] = editorFrame;
    mTimer->beginFrame(cmd);
}

uint32_t ScopeTimer::slotFor(const std::string& event) {
    if (auto it = mSlots.find(event); it != mSlots.end()) return it->second;
    if (mEvents.size() == mMaxScopes) {
        if (!mWarnedFull) log::warn("GPU timer: more than ", mMaxScopes, " scopes; '", event, "' is not timed");
        mWarnedFull = true;
        return UINT32_MAX;
    }
    const uint32_t slot = uint32_t(mEvents.size());
    mSlots[event] = slot;
    mEvents.push_back(event);
    return slot;
}

void ScopeTimer::begin(gpu::CommandList& cmd, const std::string& scope) {
    const uint32_t slot = slotFor(mPrefix + scope + "/gpu_time");
    if (slot != UINT32_MAX) mTimer->begin(cmd, slot);
}

void ScopeTimer::end(gpu::CommandList& cmd, const std::string& scope) {
    const uint32_t slot = slotFor(mPrefix + scope + "/gpu_time");
    if (slot != UINT32_MAX) mTimer->end(cmd, slot);
}

void ScopeTimer::collect() {
    record(mTimer->collect());
}

void ScopeTimer::flush() {
    record(mTimer->flush());
}

void ScopeTimer::record(const std::vector<gpu::GpuTimer::FrameTimes>& frames) {
    for (const auto& f : frames) {
        auto it = mEditorFrame.find(f.frame);
        const uint64_t frame = it != mEditorFrame.end() ? it->second : f.frame;
        if (it != mEditorFrame.end()) mEditorFrame.erase(it);
        for (size_t s = 0; s < f.ms.size() && s < mEvents.size(); ++s)
            if (!std::isnan(f.ms[s])) mProfiler.record(mEvents[s], frame, f.ms[s]);
    }
}

void ScopeTimer::reset() {
    mDevice->waitIdle();
    mTimer = std::make_unique<gpu::GpuTimer>(mDevice, mMaxScopes);
    mSlots.clear();
    mEvents.clear();
    mEditorFrame.clear();
    mWarnedFull = false;
}

}  // namespace ghost::editor
