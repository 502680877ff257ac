#include "core/Profiler.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <set>

#include "core/File.h"

namespace ghost {

namespace {
constexpr size_t kRecentCapacity = 512;
int64_t steadyNs() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}
}  // namespace

TimingStats computeStats(std::vector<double> v) {
    TimingStats s;
    s.count = v.size();
    if (v.empty()) return s;
    std::sort(v.begin(), v.end());
    s.min = v.front();
    s.max = v.back();
    s.mean = std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
    s.median = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
    double var = 0;
    for (double x : v) var += (x - s.mean) * (x - s.mean);
    s.stdDev = std::sqrt(var / double(v.size()));
    return s;
}

Profiler::Profiler() : mEpochNs(steadyNs()) {}

double Profiler::nowUs() const { return double(steadyNs() - mEpochNs) * 1e-3; }

void Profiler::record(const std::string& event, uint64_t frame, double ms) {
    std::lock_guard lock(mMutex);
    auto [it, inserted] = mEvents.try_emplace(event);
    if (inserted) mOrder.push_back(event);
    it->second.byFrame[frame] = ms;
    if (mRetain && it->second.byFrame.size() > mRetain) it->second.byFrame.erase(it->second.byFrame.begin());
    auto& r = it->second.recent;
    if (r.size() == kRecentCapacity) r.erase(r.begin());
    r.push_back(ms);
}

void Profiler::traceSpan(const std::string& name, const std::string& track, double startUs, double durationUs,
                         uint64_t frame) {
    std::lock_guard lock(mMutex);
    if (!mTraceEnabled) return;
    mSpans.push_back({name, track, startUs, durationUs, frame});
    if (mRetain && mSpans.size() > mRetain * 64) mSpans.erase(mSpans.begin(), mSpans.begin() + std::ptrdiff_t(mSpans.size() / 2));
}

void Profiler::clear() {
    std::lock_guard lock(mMutex);
    mEvents.clear();
    mOrder.clear();
    mSpans.clear();
}

std::vector<double> Profiler::records(const std::string& event) const {
    std::lock_guard lock(mMutex);
    std::vector<double> out;
    auto it = mEvents.find(event);
    if (it == mEvents.end()) return out;
    for (const auto& [frame, ms] : it->second.byFrame)
        if (frame >= mWarmup) out.push_back(ms);
    return out;
}

TimingStats Profiler::stats(const std::string& event) const { return computeStats(records(event)); }

double Profiler::recentMean(const std::string& event, size_t n) const {
    std::lock_guard lock(mMutex);
    auto it = mEvents.find(event);
    if (it == mEvents.end() || it->second.recent.empty()) return 0.0;
    const auto& r = it->second.recent;
    size_t k = std::min(n, r.size());
    return std::accumulate(r.end() - std::ptrdiff_t(k), r.end(), 0.0) / double(k);
}

std::vector<float> Profiler::recentValues(const std::string& event, size_t n) const {
    std::lock_guard lock(mMutex);
    std::vector<float> out;
    auto it = mEvents.find(event);
    if (it == mEvents.end()) return out;
    const auto& r = it->second.recent;
    size_t k = std::min(n, r.size());
    for (size_t i = r.size() - k; i < r.size(); ++i) out.push_back(float(r[i]));
    return out;
}

uint64_t Profiler::capturedFrames() const {
    std::lock_guard lock(mMutex);
    std::set<uint64_t> frames;
    for (const auto& [name, e] : mEvents)
        for (const auto& [frame, ms] : e.byFrame)
            if (frame >= mWarmup) frames.insert(frame);
    return frames.size();
}

nlohmann::json Profiler::captureJson() const {
    std::lock_guard lock(mMutex);
    nlohmann::json events = nlohmann::json::object();
    for (const auto& name : mOrder) {
        auto recs = records(name);
        TimingStats s = computeStats(recs);
        events[name] = {{"records", recs},
                        {"stats",
                         {{"min", s.min}, {"max", s.max}, {"mean", s.mean}, {"median", s.median}, {"std_dev", s.stdDev}}}};
    }
    nlohmann::json meta = mMetadata;
    meta["warmup_frames"] = mWarmup;
    return {{"frame_count", capturedFrames()}, {"events", events}, {"metadata", meta}};
}

nlohmann::json Profiler::traceJson() const {
    std::lock_guard lock(mMutex);
    nlohmann::json events = nlohmann::json::array();
    std::map<std::string, int> tids;
    for (const auto& s : mSpans) {
        auto [it, inserted] = tids.try_emplace(s.track, int(tids.size()) + 1);
        if (inserted)
            events.push_back({{"name", "thread_name"}, {"ph", "M"}, {"pid", 1}, {"tid", it->second},
                              {"args", {{"name", s.track}}}});
        events.push_back({{"name", s.name}, {"cat", s.track}, {"ph", "X"}, {"pid", 1}, {"tid", it->second},
                          {"ts", s.startUs}, {"dur", s.durationUs}, {"args", {{"frame", s.frame}}}});
    }
    return {{"traceEvents", events}, {"displayTimeUnit", "ms"}, {"otherData", mMetadata}};
}

void Profiler::writeCapture(const std::filesystem::path& path) const { writeTextFile(path, captureJson().dump(2) + "\n"); }
void Profiler::writeTrace(const std::filesystem::path& path) const { writeTextFile(path, traceJson().dump(1) + "\n"); }

}  // namespace ghost
