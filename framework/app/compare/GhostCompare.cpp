// ghost-compare: renders several methods (graphs) on scenes over the same frames, at equal GPU time or equal
// frames, measures every frame's estimate against a converged reference of its time, and writes results.json,
// results.csv, report.md and report.html (image grids, crops, error maps, plots, table, flipper) into --out.
#include <cstdio>
#include <filesystem>

#include "Comparison.h"
#include "GitCommit.h"
#include "PassLibrary.h"
#include "Plots.h"
#include "ReportHtml.h"
#include "Results.h"
#include "core/Error.h"
#include "core/File.h"

using namespace ghost;
using namespace ghost::compare;
namespace fs = std::filesystem;

namespace {

int run(CompareOptions o, const Cli& cli) {
    // Everything is checked before the first frame renders.
    auto overrides = checkOptions(o, cli);
    auto methods = resolveGraphs(o.graphs, fs::path(GHOST_SOURCE_DIR) / "graphs");
    checkScenes(o.scenes);
    const std::string python = findPlotPython();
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
    info.commit = GHOST_GIT_COMMIT;
    info.mode = o.equalTimeMode() ? "equal time" : "equal frames";
    info.exposure = o.exposure;
    const fs::path out = o.outDir;
    ensureDirectory(out);
    writeTextFile(out / "results.json", resultsJson(o, info, scenes).dump(2) + "\n");
    writeTextFile(out / "results.csv", resultsCsv(scenes));
    std::fprintf(stderr, "ghost-compare: plotting\n");
    drawPlots(python, out / "results.json", out);
    writeTextFile(out / "report.md", reportMarkdown(o, info, scenes));
    writeReportHtml(out, o, info, scenes);
    std::printf("%s\n", summaryTable(scenes, "*").c_str());
    std::printf("report: %s\n", fs::absolute(out / "report.html").string().c_str());
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        passes::registerBuiltinPasses();
        CompareOptions o;
        Cli cli("ghost-compare",
                "Compares methods (graphs) on scenes at equal time or equal frames against a converged reference, "
                "and writes results.json/csv, report.md and report.html.");
        declareOptions(cli, o);
        if (!cli.parse(argc, argv)) return 0;
        return run(o, cli);
    } catch (const Error& e) {
        std::fprintf(stderr, "ghost-compare: %s\n", e.what());
        return 1;
    } catch (const std::exception& e) {  // a failure without a message of ours: still an error, never an abort
        std::fprintf(stderr, "ghost-compare: unexpected error: %s\n", e.what());
        return 1;
    }
}
