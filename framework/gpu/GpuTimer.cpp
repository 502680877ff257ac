#include "gpu/GpuTimer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "gpu/Buffer.h"
#include "gpu/CommandList.h"
#include "gpu/Device.h"
#include "gpu/Vk.h"

namespace ghost::gpu {

namespace {
constexpr uint64_t kWordsPerQuery = 2;  // value, availability
}

GpuTimer::GpuTimer(std::shared_ptr<Device> device, uint32_t maxScopes, uint32_t latency)
    : mDevice(std::move(device)), mMaxScopes(std::max(1u, maxScopes)), mLatency(std::max(1u, latency)) {
    mSupported = mDevice->info().timestampsSupported;
    mSlots.resize(mLatency);
    for (auto& s : mSlots) s.recorded.assign(mMaxScopes, false);
    if (!mSupported) return;
    VkQueryPoolCreateInfo qi{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    qi.queryType = VK_QUERY_TYPE_TIMESTAMP;
    qi.queryCount = mLatency * mMaxScopes * 2;
    VK_CHECK(vkCreateQueryPool(mDevice->vkDevice(), &qi, nullptr, &mPool));
    mResults = mDevice->createBuffer(
        {uint64_t(qi.queryCount) * kWordsPerQuery * sizeof(uint64_t), MemoryType::Readback, "GpuTimer.results"});
    std::memset(mResults->mapped(), 0, mResults->size());
}

GpuTimer::~GpuTimer() {
    if (mPool) vkDestroyQueryPool(mDevice->vkDevice(), mPool, nullptr);
}

void GpuTimer::beginFrame(CommandList& cmd) {
    Slot& slot = mSlots[slotIndex(mFrame)];
    if (slot.pending) {
        FrameTimes early;
        if (read(slot, true, early)) mReady.push_back(std::move(early));
    }
    slot.frame = mFrame++;
    slot.pending = true;
    slot.ended = false;
    slot.tracker = cmd.tracker();
    slot.submission = cmd.tracker()->submitted + 1;
    std::fill(slot.recorded.begin(), slot.recorded.end(), false);
    if (!mSupported) return;
    cmd.flushBarriers();
    vkCmdResetQueryPool(cmd.vkCommandBuffer(), mPool, slotIndex(slot.frame) * mMaxScopes * 2, mMaxScopes * 2);
}

void GpuTimer::begin(CommandList& cmd, uint32_t scope) {
    GHOST_ASSERT(scope < mMaxScopes, "timer scope ", scope, " out of range");
    GHOST_ASSERT(mFrame > 0, "GpuTimer::begin before beginFrame");
    if (!mSupported) return;
    cmd.flushBarriers();
    const uint32_t q = slotIndex(mFrame - 1) * mMaxScopes * 2 + scope * 2;
    vkCmdWriteTimestamp2(cmd.vkCommandBuffer(), VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, mPool, q);
}

void GpuTimer::end(CommandList& cmd, uint32_t scope) {
    GHOST_ASSERT(scope < mMaxScopes, "timer scope ", scope, " out of range");
    Slot& slot = mSlots[slotIndex(mFrame - 1)];
    slot.recorded[scope] = true;
    if (!mSupported) return;
    cmd.flushBarriers();
    const uint32_t q = slotIndex(mFrame - 1) * mMaxScopes * 2 + scope * 2 + 1;
    vkCmdWriteTimestamp2(cmd.vkCommandBuffer(), VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, mPool, q);
}

void GpuTimer::endFrame(CommandList& cmd) {
    GHOST_ASSERT(mFrame > 0, "GpuTimer::endFrame before beginFrame");
    Slot& slot = mSlots[slotIndex(mFrame - 1)];
    slot.ended = true;
    if (!mSupported) return;
    // Copy only the recorded scopes: with the WAIT flag the copy waits for each query to become available, and an
    // unwritten one never would.
    cmd.track(*mResults, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, true);
    cmd.flushBarriers();
    const uint32_t first = slotIndex(slot.frame) * mMaxScopes * 2;
    for (uint32_t s = 0; s < mMaxScopes; ++s) {
        if (!slot.recorded[s]) continue;
        vkCmdCopyQueryPoolResults(cmd.vkCommandBuffer(), mPool, first + s * 2, 2, mResults->vkBuffer(),
                                  uint64_t(first + s * 2) * kWordsPerQuery * sizeof(uint64_t),
                                  kWordsPerQuery * sizeof(uint64_t),
                                  VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT | VK_QUERY_RESULT_WITH_AVAILABILITY_BIT);
    }
    cmd.hostReadBarrier(*mResults);
}

bool GpuTimer::read(Slot& slot, bool wait, FrameTimes& out) {
    out.frame = slot.frame;
    out.ms.assign(mMaxScopes, std::numeric_limits<double>::quiet_NaN());
    out.startMs.assign(mMaxScopes, std::numeric_limits<double>::quiet_NaN());
    if (!slot.ended) {
        // Never ended (a frame abandoned before submission): drop it rather than wait forever.
        slot.pending = false;
        return false;
    }
    if (slot.tracker->poll() < slot.submission) {
        if (!wait) return false;
        slot.tracker->wait(slot.submission);
    }
    if (mSupported) {
        const uint64_t* words = static_cast<const uint64_t*>(mResults->mapped());
        const uint32_t first = slotIndex(slot.frame) * mMaxScopes * 2;
        auto value = [&](uint32_t q) { return words[uint64_t(first + q) * kWordsPerQuery]; };
        const double period = mDevice->info().timestampPeriodNs * 1e-6;
        uint64_t earliest = UINT64_MAX;
        for (uint32_t s = 0; s < mMaxScopes; ++s)
            if (slot.recorded[s]) earliest = std::min<uint64_t>(earliest, value(s * 2));
        for (uint32_t s = 0; s < mMaxScopes; ++s) {
            if (!slot.recorded[s]) continue;
            const uint64_t t0 = value(s * 2), t1 = value(s * 2 + 1);
            out.ms[s] = t1 >= t0 ? double(t1 - t0) * period : 0.0;
            out.startMs[s] = double(t0 - earliest) * period;
        }
    }
    slot.pending = false;
    return true;
}

std::vector<GpuTimer::FrameTimes> GpuTimer::drain(bool wait) {
    std::vector<FrameTimes> out = std::move(mReady);
    mReady.clear();
    // Oldest first; without waiting, stop at the first incomplete frame so results stay in order.
    const uint64_t oldest = mFrame > mLatency ? mFrame - mLatency : 0;
    for (uint64_t f = oldest; f < mFrame; ++f) {
        Slot& slot = mSlots[slotIndex(f)];
        if (!slot.pending || slot.frame != f) continue;
        if (!wait && !slot.ended) break;
        FrameTimes t;
        if (read(slot, wait, t)) out.push_back(std::move(t));
        else if (!wait) break;
    }
    return out;
}

std::vector<GpuTimer::FrameTimes> GpuTimer::collect() { return drain(false); }
std::vector<GpuTimer::FrameTimes> GpuTimer::flush() { return drain(true); }

}  // namespace ghost::gpu
