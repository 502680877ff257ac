// BenchTiming: how the GPU benchmarks time work: wall-clock milliseconds, and the median of N timed submissions
// after one untimed warm-up (lavapipe compiles a pipeline at its first dispatch).
#pragma once

#include <algorithm>
#include <chrono>
#include <functional>
#include <vector>

#include "gpu/Gpu.h"

namespace ghost::bench {

inline double msSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

inline double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

// `record(cmd, pass)` records pass 0 (warm-up) .. repeat into a fresh command list; each is submitted and waited
// for. Returns the median time of passes 1..repeat, recording included.
inline double medianSubmitMs(const gpu::DevicePtr& device, uint32_t repeat,
                             const std::function<void(gpu::CommandList&, uint32_t)>& record) {
    std::vector<double> times;
    for (uint32_t pass = 0; pass <= repeat; ++pass) {
        auto cmd = device->createCommandList("bench");
        const auto t = std::chrono::steady_clock::now();
        record(*cmd, pass);
        device->submitAndWait(*cmd);
        if (pass > 0) times.push_back(msSince(t));
    }
    return median(times);
}

}  // namespace ghost::bench
