#include "WalkCuts.h"

namespace ghost::passes {

void addCutMetrics(std::map<std::string, double>& metrics, const std::string& what, const uint32_t* cuts) {
    static const char* names[kCutReasons] = {"cutMajorantWalk", "cutTentativeCollisions", "cutPathSegments",
                                             "cutRegularSteps", "cutByDriverLoopLimit"};
    double total = 0;
    for (uint32_t b = 0; b < kCutReasons; ++b) {
        metrics[names[b]] = double(cuts[b]);
        total += double(cuts[b]);
    }
    metrics["truncated" + what] = total;
}

}  // namespace ghost::passes
