#include "gpu/GpuTimer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gpu/CommandList.h"
#include "gpu/Device.h"
#include "gpu/Vk.h"

namespace ghost::gpu {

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
}

GpuTimer::~GpuTimer() {
    if (mPool) vkDestroyQueryPool(mDevice->vkDevice(), mPool, nullptr);
}

void GpuTimer::beginFrame(CommandList& cmd) {
    Slot& slot = mSlots[mFrame % mLatency];
    if (slot.pending) {
        FrameTimes early;
        read(slot, true, early);
        mReady.push_back(std::move(early));
    }
    slot.frame = mFrame++;
    slot.pending = true;
    std::fill(slot.recorded.begin(), slot.recorded.end(), false);
    if (!mSupported) return;
    // Reset from the host: the previous use of this slot is complete (read above), and a host reset clears
    // availability at once, so collect() can never mistake the old frame's results for this one's.
    (void)cmd;
    const uint32_t first = uint32_t(slot.frame % mLatency) * mMaxScopes * 2;
    vkResetQueryPool(mDevice->vkDevice(), mPool, first, mMaxScopes * 2);
}

void GpuTimer::begin(CommandList& cmd, uint32_t scope) {
    GHOST_ASSERT(scope < mMaxScopes, "timer scope ", scope, " out of range");
    if (!mSupported) return;
    cmd.flushBarriers();
    const uint32_t q = uint32_t((mFrame - 1) % mLatency) * mMaxScopes * 2 + scope * 2;
    vkCmdWriteTimestamp2(cmd.vkCommandBuffer(), VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, mPool, q);
}

void GpuTimer::end(CommandList& cmd, uint32_t scope) {
    GHOST_ASSERT(scope < mMaxScopes, "timer scope ", scope, " out of range");
    Slot& slot = mSlots[(mFrame - 1) % mLatency];
    slot.recorded[scope] = true;
    if (!mSupported) return;
    cmd.flushBarriers();
    const uint32_t q = uint32_t((mFrame - 1) % mLatency) * mMaxScopes * 2 + scope * 2 + 1;
    vkCmdWriteTimestamp2(cmd.vkCommandBuffer(), VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, mPool, q);
}

bool GpuTimer::read(Slot& slot, bool wait, FrameTimes& out) {
    out.frame = slot.frame;
    out.ms.assign(mMaxScopes, std::numeric_limits<double>::quiet_NaN());
    out.startMs.assign(mMaxScopes, std::numeric_limits<double>::quiet_NaN());
    if (mSupported) {
        const uint32_t first = uint32_t(slot.frame % mLatency) * mMaxScopes * 2;
        // Pairs of (value, availability) per query.
        std::vector<uint64_t> data(size_t(mMaxScopes) * 2 * 2);
        VkQueryResultFlags flags = VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WITH_AVAILABILITY_BIT;
        if (wait) flags |= VK_QUERY_RESULT_WAIT_BIT;
        // Only the recorded scopes are asked for: waiting on a never-written query would hang.
        for (uint32_t s = 0; s < mMaxScopes; ++s) {
            if (!slot.recorded[s]) continue;
            VkResult r = vkGetQueryPoolResults(mDevice->vkDevice(), mPool, first + s * 2, 2, sizeof(uint64_t) * 4,
                                               &data[size_t(s) * 4], sizeof(uint64_t) * 2, flags);
            if (r == VK_NOT_READY || data[size_t(s) * 4 + 1] == 0 || data[size_t(s) * 4 + 3] == 0) return false;
            VK_CHECK(r);
        }
        const double period = mDevice->info().timestampPeriodNs * 1e-6;
        uint64_t earliest = UINT64_MAX;
        for (uint32_t s = 0; s < mMaxScopes; ++s)
            if (slot.recorded[s]) earliest = std::min<uint64_t>(earliest, data[size_t(s) * 4]);
        for (uint32_t s = 0; s < mMaxScopes; ++s) {
            if (!slot.recorded[s]) continue;
            const uint64_t t0 = data[size_t(s) * 4], t1 = data[size_t(s) * 4 + 2];
            out.ms[s] = t1 >= t0 ? double(t1 - t0) * period : 0.0;
            out.startMs[s] = double(t0 - earliest) * period;
        }
    }
    slot.pending = false;
    return true;
}

std::vector<GpuTimer::FrameTimes> GpuTimer::collect() {
    std::vector<FrameTimes> out = std::move(mReady);
    mReady.clear();
    // Oldest first; stop at the first incomplete frame so results stay in order.
    const uint64_t oldest = mFrame > mLatency ? mFrame - mLatency : 0;
    for (uint64_t f = oldest; f < mFrame; ++f) {
        Slot& slot = mSlots[f % mLatency];
        if (!slot.pending || slot.frame != f) continue;
        FrameTimes t;
        if (!read(slot, false, t)) break;
        out.push_back(std::move(t));
    }
    return out;
}

std::vector<GpuTimer::FrameTimes> GpuTimer::flush() {
    std::vector<FrameTimes> out = std::move(mReady);
    mReady.clear();
    const uint64_t oldest = mFrame > mLatency ? mFrame - mLatency : 0;
    for (uint64_t f = oldest; f < mFrame; ++f) {
        Slot& slot = mSlots[f % mLatency];
        if (!slot.pending || slot.frame != f) continue;
        FrameTimes t;
        read(slot, true, t);
        out.push_back(std::move(t));
    }
    return out;
}

}  // namespace ghost::gpu
