#include "RunComparison.h"

#include <cstdio>
#include <filesystem>

#include "Comparison.h"
#include "Plots.h"
#include "ReportHtml.h"
#include "Results.h"
#include "core/Error.h"
#include "core/File.h"

namespace ghost::compare {

namespace fs = std::filesystem;

ComparisonOutcome runComparison(CompareOptions o, const std::vector<PropertyOverride>& overrides,
                                const std::string& commit, bool requirePlots) {
    // Everything is checked before the first frame renders.
    auto methods = resolveGraphs(o.graphs, fs::path(GHOST_SOURCE_DIR) / "graphs");
    checkScenes(o.scenes);
    std::string python;
    try {
        python = findPlotPython();
    } catch (const Error& e) {
        if (requirePlots) throw;
        std::fprintf(stderr, "%s: the report goes without its plots\n", e.what());
    }
    if (o.cacheDir.empty()) o.cacheDir = GHOST_REFERENCE_CACHE_DIR;
    // Outputs that cannot be written are found now, not after the references and methods have rendered.
    checkWritable(fs::path(o.outDir) / "results.json", "option --out");
    if (o.reference == "auto") checkWritable(fs::path(o.cacheDir) / "entry.exr", "option --cache");
    Comparison comparison(o, methods, overrides);
    comparison.prepare();

    const auto scenes = comparison.run();
    RunInfo info;
    info.device = comparison.device().info().name;
    info.driver = comparison.device().info().driverName + " " + comparison.device().info().driverInfo;
    info.commit = commit;
    info.mode = o.equalTimeMode() ? "equal time" : "equal frames";
    info.exposure = o.exposure;
    const fs::path out = o.outDir;
    ensureDirectory(out);
    ComparisonOutcome outcome;
    outcome.results = resultsJson(o, info, scenes);
    writeTextFile(out / "results.json", outcome.results.dump(2) + "\n");
    writeTextFile(out / "results.csv", resultsCsv(scenes));
    if (!python.empty()) {
        std::fprintf(stderr, "ghost-compare: plotting\n");
        drawPlots(python, out / "results.json", out);
        outcome.plotted = true;
    }
    writeTextFile(out / "report.md", reportMarkdown(o, info, scenes));
    writeReportHtml(out, o, info, scenes);
    outcome.summary = summaryTable(scenes, "*");
    return outcome;
}

}  // namespace ghost::compare
