// ghost-compare: renders several methods (graphs) on scenes over the same frames, at equal GPU time or equal
// frames, measures every frame's estimate against a converged reference of its time, and writes results.json,
// results.csv, report.md and report.html (image grids, crops, error maps, plots, table, flipper) into --out.
#include <cstdio>
#include <filesystem>

#include "GitCommit.h"
#include "PassLibrary.h"
#include "RunComparison.h"
#include "core/Error.h"

using namespace ghost;
using namespace ghost::compare;
namespace fs = std::filesystem;

namespace {

int run(CompareOptions o, const Cli& cli) {
    const auto overrides = checkOptions(o, cli);
    const ComparisonOutcome outcome = runComparison(o, overrides, GHOST_GIT_COMMIT);
    std::printf("%s\n", outcome.summary.c_str());
    std::printf("report: %s\n", fs::absolute(fs::path(o.outDir) / "report.html").string().c_str());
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
