#include "EqualTime.h"

#include <algorithm>
#include <cmath>

namespace ghost::compare {

Calibration calibrationOf(const std::vector<FrameTiming>& timings, const std::vector<std::string>& samplerPasses,
                          uint32_t spp) {
    Calibration c;
    c.spp = spp;
    if (timings.empty()) return c;
    for (const auto& [pass, ms] : timings.front().passMs) {
        const double median = medianPassMs(timings, pass);
        if (std::find(samplerPasses.begin(), samplerPasses.end(), pass) != samplerPasses.end())
            c.samplerMs += median;
        else
            c.overheadMs += median;
    }
    return c;
}

uint32_t sppForTime(double targetMs, double overheadMs, double perPathMs) {
    if (!(perPathMs > 0)) return 1;
    const double n = std::round((targetMs - overheadMs) / perPathMs);
    return uint32_t(std::clamp(std::isfinite(n) ? n : 1.0, 1.0, 4096.0));
}

}  // namespace ghost::compare
