// VolumeSequence: loads the frames of an animated volume on a worker thread ahead of the clock. request(frame)
// returns the frame if it is ready (or waits for it when asked) and queues the next `prefetch` frames (wrapping
// when the sequence loops), so that read + NanoVDB conversion + majorant building never stall a rendered frame.
// Frames outside the window [frame - 1, frame + prefetch] are dropped. A frame that failed to load rethrows its
// error when it is requested.
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <thread>

namespace ghost {

struct VolumeFrame;

class VolumeSequence {
public:
    using Loader = std::function<std::shared_ptr<const VolumeFrame>(int frame)>;

    VolumeSequence(Loader loader, int firstFrame, int lastFrame, bool loop, int prefetch);
    ~VolumeSequence();
    VolumeSequence(const VolumeSequence&) = delete;
    VolumeSequence& operator=(const VolumeSequence&) = delete;

    // Adds a frame loaded elsewhere (the first frame, loaded synchronously).
    void insert(int frame, std::shared_ptr<const VolumeFrame> data);
    // The frame if ready (nullptr if not yet, unless `wait`); queues the prefetch window after it.
    std::shared_ptr<const VolumeFrame> request(int frame, bool wait);
    bool isReady(int frame) const;
    // Number of frames the worker has loaded so far (for tests and statistics).
    int loadedCount() const;

private:
    std::vector<int> window(int frame) const;
    void workerLoop();

    Loader mLoader;
    int mFirst, mLast;
    bool mLoop;
    int mPrefetch;

    mutable std::mutex mMutex;
    std::condition_variable mWake;    // work queued or stop
    std::condition_variable mLoaded;  // a frame finished
    std::deque<int> mQueue;
    std::set<int> mInFlight;
    std::map<int, std::shared_ptr<const VolumeFrame>> mFrames;
    std::map<int, std::exception_ptr> mErrors;
    int mLoadedCount = 0;
    bool mStop = false;
    std::thread mWorker;
};

}  // namespace ghost
