// PartialRender: references split across machines. `ghost-render --sample-range A:B` renders frames A .. B-1 of
// a graph's deterministic frame sequence (frame k draws the random numbers frame k of a full render draws) and
// writes each accumulated output as the SUM over those frames, with the range and the run's identity in the EXR
// header; `ghost-merge` adds such partials and divides by the frames they cover. A "sample" here is one frame of
// the graph (graphs/reference.json: 16 paths per pixel), so [0, N) merged is the N-frame render.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/Image.h"

namespace ghost::app {

struct SampleRange {
    uint64_t begin = 0, end = 0;  // [begin, end)
    uint64_t count() const { return end - begin; }
    std::string str() const { return std::to_string(begin) + ":" + std::to_string(end); }
};

// "A:B" with A < B; errors name `option` ("option --sample-range").
SampleRange parseSampleRange(const std::string& text, const std::string& option);

// Header keys.
inline constexpr const char* kPartialKind = "ghost.partial";      // "sum" (a partial) or "mean" (merged)
inline constexpr const char* kPartialBegin = "ghost.sampleBegin";
inline constexpr const char* kPartialEnd = "ghost.sampleEnd";
inline constexpr const char* kPartialRun = "ghost.run";           // what must agree between partials (JSON)

ExrAttributes partialAttributes(const SampleRange& range, const std::string& kind, const std::string& run);

struct Partial {
    std::filesystem::path file;
    SampleRange range;
    std::string run;
    Image sum;
};

// Reads a partial written by ghost-render --sample-range; errors name the file and the missing or bad key.
Partial readPartial(const std::filesystem::path& file);

// The mean of partials of one run: refuses a mix of runs, overlapping ranges and gaps between them (naming
// the files and the ranges). `covered` receives [first begin, last end).
Image mergePartials(std::vector<Partial> partials, SampleRange& covered);

}  // namespace ghost::app
