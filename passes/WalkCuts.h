// WalkCuts: the counters of shaders/limits.glsl on the host. Kernels that trace paths keep one counter per cut
// reason (bit b of gWalkCuts: paths or replays that reason cut short); passes report them as metrics under one set
// of names, so ghost-render, the tests and the comparison read them alike.
#pragma once

#include <cstdint>
#include <map>
#include <string>

namespace ghost::passes {

constexpr uint32_t kCutReasons = 5;  // shaders/limits.glsl kCutCount
constexpr uint32_t kCutByDriverLoopLimit = 4;  // the reason index of shaders/limits.glsl kCutLoop (bit 4)

// Adds cutMajorantWalk, cutTentativeCollisions, cutPathSegments, cutRegularSteps, cutByDriverLoopLimit (from
// cuts[0 .. kCutReasons - 1]) and their sum as truncated<what> (e.g. truncatedPaths).
void addCutMetrics(std::map<std::string, double>& metrics, const std::string& what, const uint32_t* cuts);

}  // namespace ghost::passes
