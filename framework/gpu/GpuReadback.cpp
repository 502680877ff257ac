// GpuReadback: the ring of host copies behind GpuReadback<T> (see GpuReadback.h).
#include "gpu/GpuReadback.h"

#include "core/Error.h"

namespace ghost::gpu {

ReadbackRing::ReadbackRing(DevicePtr device, uint64_t bytes, std::string name)
    : mDevice(std::move(device)), mName(std::move(name)) {
    resize(bytes);
}

void ReadbackRing::resize(uint64_t bytes) {
    GHOST_ASSERT(bytes > 0, "readback '", mName, "': nothing to read back");
    mBytes = bytes;
    mBuffer = mDevice->createBuffer({bytes, MemoryType::DeviceLocal, mName});
    for (size_t i = 0; i < kSlots; ++i) {
        mSlots[i] = {};
        mSlots[i].host = mDevice->createBuffer({bytes, MemoryType::Readback, mName + ".readback" + std::to_string(i)});
    }
    mRecorded = 0;
}

void ReadbackRing::record(CommandList& cmd, uint64_t tag) {
    // The oldest slot: with more slots than frames in flight its last copy has been read or superseded.
    Slot& s = mSlots[mRecorded % kSlots];
    cmd.copyBuffer(*mBuffer, *s.host, mBytes);
    cmd.hostReadBarrier(*s.host);
    s.tracker = cmd.tracker();
    s.submission = s.tracker->submitted + 1;
    s.sequence = ++mRecorded;
    s.tag = tag;
}

const ReadbackRing::Slot* ReadbackRing::newest(bool wait) const {
    const Slot* best = nullptr;
    for (const auto& s : mSlots) {
        if (!s.sequence || s.tracker->submitted < s.submission) continue;  // never recorded, or not submitted yet
        if (!wait && s.tracker->poll() < s.submission) continue;
        if (!best || s.sequence > best->sequence) best = &s;
    }
    if (best && wait) best->tracker->wait(best->submission);
    return best;
}

}  // namespace ghost::gpu
