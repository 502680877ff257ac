// EqualTime: how many paths per pixel the Null-Scattering graph gets so that its GPU frame time matches another
// method's, measured on this device in the same run:
//   1. target T: the median GPU frame time (every pass, frames after the first) of the method matched;
//   2. calibrate: null_scattering at 1 path per pixel for 4 frames at the first frame's time; the median of the
//      passes with an `spp` property (the PathTracer) is c_1, the median of the other passes o;
//   3. n_0 = round((T - o) / c_1), clamped to [1, 4096]; when n_0 > 1, a second calibration at n_0 paths gives
//      the cost per path c = (sampler ms at n_0) / n_0, and n = round((T - o) / c), clamped to [1, 4096].
// The GPU time is linear in the paths per pixel of one dispatch, so the second step corrects the fixed
// per-dispatch cost the first one folds into c_1. The run at n is measured like every method, and the report
// gives its ratio to T.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "GraphRun.h"

namespace ghost::compare {

struct Calibration {
    uint32_t spp = 0;
    double samplerMs = 0;   // median GPU ms of the passes with an spp property
    double overheadMs = 0;  // median GPU ms of the other passes
    std::vector<double> times;  // the scene time of each frame it rendered (results.json "times")
};

struct EqualTimeChoice {
    std::string matched;  // the method whose time is matched ("" when there is none)
    double targetMs = 0;
    std::vector<Calibration> calibrations;
    uint32_t spp = 1;
};

// Splits a run's per-pass medians into sampler (passes in `samplerPasses`) and overhead.
Calibration calibrationOf(const std::vector<FrameTiming>& timings, const std::vector<std::string>& samplerPasses,
                          uint32_t spp);
// round((targetMs - overheadMs) / perPathMs) clamped to [1, 4096].
uint32_t sppForTime(double targetMs, double overheadMs, double perPathMs);

}  // namespace ghost::compare
