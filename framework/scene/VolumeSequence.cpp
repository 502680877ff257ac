// VolumeSequence: a one-thread prefetching frame cache.
#include "scene/VolumeSequence.h"

#include <algorithm>

#include "core/Error.h"

namespace ghost {

VolumeSequence::VolumeSequence(Loader loader, int firstFrame, int lastFrame, bool loop, int prefetch)
    : mLoader(std::move(loader)), mFirst(firstFrame), mLast(lastFrame), mLoop(loop), mPrefetch(std::max(prefetch, 0)) {
    GHOST_ASSERT(mLast >= mFirst, "empty sequence");
    mWorker = std::thread([this] { workerLoop(); });
}

VolumeSequence::~VolumeSequence() {
    {
        std::lock_guard<std::mutex> lock(mMutex);
        mStop = true;
        mQueue.clear();
    }
    mWake.notify_all();
    mWorker.join();
}

void VolumeSequence::insert(int frame, std::shared_ptr<const VolumeFrame> data) {
    std::lock_guard<std::mutex> lock(mMutex);
    mFrames[frame] = std::move(data);
}

std::vector<int> VolumeSequence::window(int frame) const {
    std::vector<int> w{frame};
    const int count = mLast - mFirst + 1;
    for (int i = 1; i <= mPrefetch && i < count; ++i) {
        int f = frame + i;
        if (f > mLast) {
            if (!mLoop) break;
            f = mFirst + (f - mFirst) % count;
        }
        w.push_back(f);
    }
    return w;
}

std::shared_ptr<const VolumeFrame> VolumeSequence::request(int frame, bool wait) {
    GHOST_ASSERT(frame >= mFirst && frame <= mLast, "frame ", frame, " outside the sequence");
    std::unique_lock<std::mutex> lock(mMutex);
    // Queue the window in order, drop what fell out of it (keeping the frame before, still on screen).
    const std::vector<int> w = window(frame);
    std::set<int> keep(w.begin(), w.end());
    keep.insert(frame > mFirst ? frame - 1 : (mLoop ? mLast : frame));
    for (auto it = mFrames.begin(); it != mFrames.end();) it = keep.count(it->first) ? std::next(it) : mFrames.erase(it);
    mQueue.clear();
    for (int f : w)
        if (!mFrames.count(f) && !mInFlight.count(f) && !mErrors.count(f)) mQueue.push_back(f);
    mWake.notify_all();

    auto ready = [&] { return mFrames.count(frame) || mErrors.count(frame); };
    if (wait) mLoaded.wait(lock, ready);
    if (auto e = mErrors.find(frame); e != mErrors.end()) std::rethrow_exception(e->second);
    auto it = mFrames.find(frame);
    return it == mFrames.end() ? nullptr : it->second;
}

bool VolumeSequence::isReady(int frame) const {
    std::lock_guard<std::mutex> lock(mMutex);
    return mFrames.count(frame) > 0;
}

int VolumeSequence::loadedCount() const {
    std::lock_guard<std::mutex> lock(mMutex);
    return mLoadedCount;
}

void VolumeSequence::workerLoop() {
    std::unique_lock<std::mutex> lock(mMutex);
    while (true) {
        mWake.wait(lock, [&] { return mStop || !mQueue.empty(); });
        if (mStop) return;
        const int frame = mQueue.front();
        mQueue.pop_front();
        mInFlight.insert(frame);
        lock.unlock();

        // Load without the lock: read, convert, build the majorant.
        std::shared_ptr<const VolumeFrame> data;
        std::exception_ptr error;
        try {
            data = mLoader(frame);
        } catch (...) {
            error = std::current_exception();
        }

        lock.lock();
        mInFlight.erase(frame);
        if (error) mErrors[frame] = error;
        else mFrames[frame] = std::move(data), ++mLoadedCount;
        mLoaded.notify_all();
    }
}

}  // namespace ghost
