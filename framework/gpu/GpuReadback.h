// GpuReadback<T>: values a kernel writes into a device-local buffer (counters, partial sums), read on the CPU a
// frame or two later without stalling a frame. Each record() copies the buffer into the next of a ring of
// host-visible buffers (more than the frames in flight) and notes the submission that carries the copy. latest()
// returns the newest copy whose submission has completed (a fence poll, never a wait): the editor UI calls it
// every frame. read() returns the newest submitted copy, waiting only when it has not completed yet (metrics at
// the end of a run, tests); a copy recorded into a list not yet submitted is skipped, never waited for.
//
//   GpuReadback<uint32_t> mStats{mDevice, 4, "PathTracer.stats"};  // constructor: 4 counters, zeroed
//   ctx.cmd->fillBuffer(*mStats.buffer(), 0);                       // execute(): restart the counters
//   vars["Stats"] = mStats.buffer();                                 // kernels write the device-local buffer
//   mStats.record(*ctx.cmd, ctx.globalFrame);                        // last in execute(): copy + host barrier
//   uint32_t paths = mStats.read().values[2];                        // metrics(): may wait for the GPU
//   const auto& s = mStats.latest();                                 // renderUI(): s.valid, s.tag, s.values
// T must be trivially copyable (the buffer holds count() of them, tightly packed as the kernel's std430 array).
#pragma once

#include <cstring>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "gpu/Buffer.h"
#include "gpu/CommandList.h"
#include "gpu/Device.h"

namespace ghost::gpu {

// The untyped ring behind GpuReadback<T>: a device buffer and kSlots host copies with their submissions.
class ReadbackRing {
public:
    static constexpr size_t kSlots = 4;
    struct Slot {
        BufferPtr host;
        std::shared_ptr<SubmissionTracker> tracker;
        uint64_t submission = 0;  // the tracker's submission that carries the copy
        uint64_t sequence = 0;    // 1 for the first record(), 0: never recorded
        uint64_t tag = 0;
    };
    ReadbackRing(DevicePtr device, uint64_t bytes, std::string name);
    void resize(uint64_t bytes);
    void record(CommandList& cmd, uint64_t tag);
    // The newest slot whose copy has completed (wait = false) or was submitted, then waited for (wait = true);
    // nullptr when there is none.
    const Slot* newest(bool wait) const;
    const BufferPtr& buffer() const { return mBuffer; }
    uint64_t bytes() const { return mBytes; }

private:
    DevicePtr mDevice;
    std::string mName;
    uint64_t mBytes = 0;
    BufferPtr mBuffer;
    Slot mSlots[kSlots];
    uint64_t mRecorded = 0;
};

template <typename T>
class GpuReadback {
    static_assert(std::is_trivially_copyable_v<T>, "GpuReadback copies raw bytes");

public:
    struct Snapshot {
        std::vector<T> values;  // zeros until a copy has been read
        uint64_t tag = 0;       // what record() was given (e.g. the frame)
        bool valid = false;     // a recorded copy has been read
    };

    GpuReadback(DevicePtr device, size_t count, std::string name)
        : mRing(std::move(device), count * sizeof(T), std::move(name)) {
        mSnapshot.values.assign(count, T{});
    }

    // The device-local buffer kernels write (storage buffer, copy source and destination).
    const BufferPtr& buffer() const { return mRing.buffer(); }
    size_t count() const { return mSnapshot.values.size(); }
    // New buffers of `count` elements; earlier copies are forgotten. The GPU must be done with the old buffers (a
    // recompile waits for the device).
    void resize(size_t count) {
        mRing.resize(count * sizeof(T));
        mSnapshot = {};
        mSnapshot.values.assign(count, T{});
        mSequence = 0;
    }
    // Records the copy into the next host buffer and the barrier that makes it visible to the host.
    void record(CommandList& cmd, uint64_t tag = 0) { mRing.record(cmd, tag); }
    // The newest submitted copy; waits for it when it has not completed.
    const Snapshot& read() const { return update(mRing.newest(true)); }
    // The newest completed copy; never waits.
    const Snapshot& latest() const { return update(mRing.newest(false)); }

private:
    const Snapshot& update(const ReadbackRing::Slot* slot) const {
        if (slot && slot->sequence > mSequence) {
            std::memcpy(mSnapshot.values.data(), slot->host->mapped(), mSnapshot.values.size() * sizeof(T));
            mSnapshot.tag = slot->tag;
            mSnapshot.valid = true;
            mSequence = slot->sequence;
        }
        return mSnapshot;
    }

    ReadbackRing mRing;
    mutable Snapshot mSnapshot;
    mutable uint64_t mSequence = 0;  // of the copy in mSnapshot
};

}  // namespace ghost::gpu
