#include "GhostStage.h"

namespace ghost::passes::restir {

namespace {

// Adds `prefix`.<outcome> and `prefix`Ratio.<replay|mapped>.<bin> for the block at `words`.
void addShiftMetrics(std::map<std::string, double>& m, const std::string& prefix, const uint32_t* words) {
    static const char* outcomes[kShiftOutcomes] = {"success",      "endedEarly", "otherEvent", "ruleChanged",
                                                   "blocked",      "notScatter", "badJacobian", "noNeighbour"};
    static const char* bins[kShiftRatioBins] = {"lt0.0625", "lt0.25", "lt1", "lt2", "lt4", "ge4"};
    for (uint32_t i = 0; i < kShiftOutcomes; ++i) m[prefix + "." + outcomes[i]] = double(words[i]);
    for (uint32_t kind = 0; kind < 2; ++kind)
        for (uint32_t b = 0; b < kShiftRatioBins; ++b)
            m[prefix + "Ratio." + (kind ? "mapped." : "replay.") + bins[b]] =
                double(words[kShiftOutcomes + kind * kShiftRatioBins + b]);
}

void addShiftCostMetrics(std::map<std::string, double>& m, const uint32_t* words) {
    const double shifts = double(words[0]), segments = counter64(&words[1]);
    m["shifts"] = shifts;
    m["shiftSegments"] = segments;
    m["segmentsPerShift"] = shifts > 0 ? segments / shifts : 0.0;
    const double laneWork = counter64(&words[3]), groupWork = counter64(&words[5]);
    if (groupWork > 0) m["laneOccupancy"] = laneWork / groupWork;
}

}  // namespace

std::map<std::string, double> reuseShiftMetrics(const char* shifted, const std::vector<uint32_t>& v) {
    std::map<std::string, double> m = {
        {shifted, double(v[0])}, {"failedShifts", double(v[1])}, {"replayCollisions", counter64(&v[2])}};
    addCutMetrics(m, "Replays", &v[4]);
    m["reconnectionShifts"] = double(v[4 + kCutReasons]);
    m["failedReconnectionShifts"] = double(v[5 + kCutReasons]);
    if (std::string(shifted) == "neighbourShifts") m["pairingMismatches"] = double(v[6 + kCutReasons]);
    addShiftMetrics(m, "shift", &v[kReuseForwardShifts]);
    addShiftMetrics(m, "inverseShift", &v[kReuseForwardShifts + kShiftStatsWords]);
    addShiftCostMetrics(m, &v[kReuseCost]);
    return m;
}

}  // namespace ghost::passes::restir
