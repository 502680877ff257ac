// ScopeTimer: named GPU scopes for the editor, on one gpu::GpuTimer. A scope's name is joined to the current
// prefix ("/frame/<graph>/") to form a profiler event ("/frame/<graph>/<scope>/gpu_time", Falcor's key layout);
// each name gets a timer slot on first use. Results arrive a few frames late (GpuTimer never blocks) and are
// recorded into the ghost::Profiler under the editor frame that recorded them.
//
//   timer.beginFrame(cmd, frame);   timer.setPrefix("/frame/TestPattern/");
//   timer.begin(cmd, "Pattern"); ... timer.end(cmd, "Pattern");
//   timer.endFrame(cmd);            // before submitting
//   timer.collect();                // after submission, every frame
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/Profiler.h"
#include "gpu/Gpu.h"

namespace ghost::editor {

class ScopeTimer {
public:
    ScopeTimer(gpu::DevicePtr device, Profiler& profiler, uint32_t maxScopes = 64);

    void beginFrame(gpu::CommandList& cmd, uint64_t editorFrame);
    void setPrefix(std::string prefix) { mPrefix = std::move(prefix); }
    void begin(gpu::CommandList& cmd, const std::string& scope);
    void end(gpu::CommandList& cmd, const std::string& scope);
    // After the frame's last scope, before the command list is submitted.
    void endFrame(gpu::CommandList& cmd) { mTimer->endFrame(cmd); }
    // Records every completed frame's scopes into the profiler.
    void collect();
    // The same for every frame ended so far, waiting for the GPU (end of a run).
    void flush();
    // Forgets all scopes (graph switch): waits for the device, so no result of the old set arrives later.
    void reset();
    bool supported() const { return mTimer && mTimer->supported(); }

private:
    uint32_t slotFor(const std::string& event);
    void record(const std::vector<gpu::GpuTimer::FrameTimes>& frames);

    gpu::DevicePtr mDevice;
    Profiler& mProfiler;
    uint32_t mMaxScopes;
    std::unique_ptr<gpu::GpuTimer> mTimer;
    std::string mPrefix;
    std::map<std::string, uint32_t> mSlots;     // event name -> timer scope
    std::vector<std::string> mEvents;           // timer scope -> event name
    std::map<uint64_t, uint64_t> mEditorFrame;  // timer frame -> editor frame, until collected
    bool mWarnedFull = false;
};

}  // namespace ghost::editor
