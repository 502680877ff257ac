// ReportHtml: report.html, a static page (no server) beside its PNGs: per scene an image grid (the reference and
// every method side by side, each with two zoomed crops where the errors differ most), false-colour error maps
// with a legend, the MAPE-per-frame and MAPE-vs-time plots (PNGs from plot_results.py), the table of MAPE /
// relMSE / GPU ms with the best entries marked, and an image flipper: keys 1, 2, 3, ... show a method, R the
// reference. Opening it as report.html#selftest runs the flipper through its key handler and writes what it
// saw into <body data-selftest-...> (for the headless-browser test).
#pragma once

#include <filesystem>
#include <vector>

#include "Results.h"

namespace ghost::compare {

// Writes the PNGs of every scene (tone-mapped renders, error maps, crops) under dir/<scene>/ and report.html.
void writeReportHtml(const std::filesystem::path& dir, const CompareOptions& o, const RunInfo& info,
                     const std::vector<SceneResult>& scenes);

}  // namespace ghost::compare
