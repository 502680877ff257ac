// GpuTimer: GPU durations of named scopes from timestamp queries, read a few frames late so the CPU never
// waits for the GPU. Each frame in flight has its own range of queries (a ring of `latency` frames). At the end
// of a frame the command list itself copies the frame's results into host-visible memory; collect() reads the
// frames whose submissions have completed (a fence poll) and never calls into the driver's query readback,
// which on some drivers (lavapipe) waits for the whole device.
//
//   timer.beginFrame(cmd);            // once per frame, before any scope
//   timer.begin(cmd, 0); ... timer.end(cmd, 0);
//   timer.endFrame(cmd);              // after the last scope, before submitting
//   for (auto& f : timer.collect()) use(f.frame, f.ms[0]);
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <memory>
#include <vector>

namespace ghost::gpu {

class Device;
class CommandList;
class Buffer;
struct SubmissionTracker;

class GpuTimer {
public:
    GpuTimer(std::shared_ptr<Device> device, uint32_t maxScopes, uint32_t latency = 4);
    ~GpuTimer();
    GpuTimer(const GpuTimer&) = delete;
    GpuTimer& operator=(const GpuTimer&) = delete;

    struct FrameTimes {
        uint64_t frame = 0;
        std::vector<double> ms;       // per scope; NaN for scopes not recorded that frame
        std::vector<double> startMs;  // per scope: start relative to the frame's earliest timestamp (NaN if none)
    };

    // Starts frame N+1. When the ring slot still holds an uncollected frame (the caller ran more than `latency`
    // frames ahead of the GPU) that frame is waited for and read first; its result goes to the next collect().
    void beginFrame(CommandList& cmd);
    void begin(CommandList& cmd, uint32_t scope);
    void end(CommandList& cmd, uint32_t scope);
    // Records the copy of this frame's results; the frame must be submitted on the same list afterwards.
    void endFrame(CommandList& cmd);
    // Complete frames, oldest first. Never blocks.
    std::vector<FrameTimes> collect();
    // Every frame ended so far, waiting for the GPU (end of a capture).
    std::vector<FrameTimes> flush();

    uint32_t maxScopes() const { return mMaxScopes; }
    uint64_t framesBegun() const { return mFrame; }
    bool supported() const { return mSupported; }

private:
    struct Slot {
        std::shared_ptr<SubmissionTracker> tracker;  // the list recording this frame
        uint64_t submission = 0;                      // its submission that carries the frame
        uint64_t frame = 0;
        bool pending = false;
        bool ended = false;
        std::vector<bool> recorded;  // per scope: both timestamps written
    };
    bool read(Slot& slot, bool wait, FrameTimes& out);
    std::vector<FrameTimes> drain(bool wait);
    uint32_t slotIndex(uint64_t frame) const { return uint32_t(frame % mLatency); }

    std::shared_ptr<Device> mDevice;
    uint32_t mMaxScopes, mLatency;
    VkQueryPool mPool = VK_NULL_HANDLE;
    std::shared_ptr<Buffer> mResults;  // per slot: (value, availability) pairs of 64-bit words
    std::vector<Slot> mSlots;
    uint64_t mFrame = 0;  // frames begun
    bool mSupported = false;
    std::vector<FrameTimes> mReady;  // read early by beginFrame
};

}  // namespace ghost::gpu
