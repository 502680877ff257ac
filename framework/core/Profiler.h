// Profiler: per-frame timings of named events (a pass's GPU time, its CPU time) and the two capture formats:
// - Falcor's layout: {"frame_count": N, "events": {"/frame/<graph>/<pass>/gpu_time": {"records": [ms...],
//   "stats": {"min", "max", "mean", "median", "std_dev"}}, ...}, "metadata": {...}}
// - Chrome trace events (chrome://tracing, Perfetto): complete events ("ph": "X") in microseconds.
// Data only: the render graph feeds it CPU times as frames run and GPU times when the GPU timer delivers them.
// Thread-safe: the editor's render thread records while its window thread draws the profiler panel.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace ghost {

struct TimingStats {
    double min = 0, max = 0, mean = 0, median = 0, stdDev = 0;
    size_t count = 0;
};
TimingStats computeStats(std::vector<double> values);

class Profiler {
public:
    // Events recorded for frames before warmupFrames are kept out of captures (shader JIT, first-touch costs).
    void setWarmupFrames(uint64_t frames) { mWarmup = frames; }
    uint64_t warmupFrames() const { return mWarmup; }
    void setMetadata(const std::string& key, nlohmann::json value) {
        std::lock_guard lock(mMutex);
        mMetadata[key] = std::move(value);
    }
    // Bounds memory for long interactive sessions: keep only the last n frames per event and the last n * 64
    // trace spans (0 = keep everything, the default for captures).
    void setRetainedFrames(size_t n) { mRetain = n; }
    // Trace spans are recorded only when enabled (ghost-render --trace turns it on).
    void setTraceEnabled(bool on) { mTraceEnabled = on; }
    bool traceEnabled() const { return mTraceEnabled; }

    // One value (ms) of an event for a frame. Events keep the order in which they were first recorded.
    void record(const std::string& event, uint64_t frame, double ms);
    // A span for the trace (microseconds since the profiler's epoch); track names the row, e.g. "CPU" or "GPU".
    void traceSpan(const std::string& name, const std::string& track, double startUs, double durationUs,
                   uint64_t frame);
    double nowUs() const;  // microseconds since construction

    // Drops all events (the set of events is rebuilt when the graph changes).
    void clear();

    std::vector<std::string> eventNames() const {
        std::lock_guard lock(mMutex);
        return mOrder;
    }
    // Values for frames >= warmup, in frame order.
    std::vector<double> records(const std::string& event) const;
    TimingStats stats(const std::string& event) const;
    // Mean of the last n recorded values (any frame), for the editor's moving averages.
    double recentMean(const std::string& event, size_t n) const;
    // Last n values, oldest first (history plots).
    std::vector<float> recentValues(const std::string& event, size_t n) const;
    uint64_t capturedFrames() const;  // distinct frames >= warmup that have any record

    nlohmann::json captureJson() const;
    nlohmann::json traceJson() const;
    void writeCapture(const std::filesystem::path& path) const;
    void writeTrace(const std::filesystem::path& path) const;

private:
    struct Event {
        std::map<uint64_t, double> byFrame;
        std::vector<double> recent;  // ring of recent values
    };
    mutable std::recursive_mutex mMutex;
    std::map<std::string, Event> mEvents;
    std::vector<std::string> mOrder;
    struct Span {
        std::string name, track;
        double startUs, durationUs;
        uint64_t frame;
    };
    std::vector<Span> mSpans;
    nlohmann::json mMetadata = nlohmann::json::object();
    uint64_t mWarmup = 0;
    int64_t mEpochNs = 0;
    size_t mRetain = 0;
    bool mTraceEnabled = true;

public:
    Profiler();
};

}  // namespace ghost
