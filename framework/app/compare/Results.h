// Results: a comparison's numbers as files: results.json (the run's settings, and scene x method x frame),
// results.csv (one row per scene x method x frame), and the summary table (per scene and method: mean MAPE and
// relMSE over the frames, median GPU ms per frame, best entries marked) that report.md and the terminal show.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "Comparison.h"

namespace ghost::compare {

struct RunInfo {
    std::string device, driver, commit, mode;
    float exposure = 0;
};

nlohmann::json resultsJson(const CompareOptions& o, const RunInfo& info, const std::vector<SceneResult>& scenes);
std::string resultsCsv(const std::vector<SceneResult>& scenes);
// A Markdown table; `marker` wraps the best entry of each column ("**" in Markdown).
std::string summaryTable(const std::vector<SceneResult>& scenes, const std::string& marker);
// The index of the best method of a scene for a column (lowest value), for marking.
size_t bestMethod(const SceneResult& s, double (*value)(const MethodResult&));
double meanMapeOf(const MethodResult& m);
double meanRelMseOf(const MethodResult& m);
double gpuMsOf(const MethodResult& m);
// "null_scattering at 6 paths per pixel matches ghost_restir (41.2 ms GPU per frame; measured 40.1 ms, 0.97x)",
// or "" when the method had no equal-time choice.
std::string equalTimeSentence(const MethodResult& m);
// Every Null-Scattering entry's sentence (one per method matched), or "".
std::string equalTimeSentence(const SceneResult& s);
std::string reportMarkdown(const CompareOptions& o, const RunInfo& info, const std::vector<SceneResult>& scenes);

}  // namespace ghost::compare
