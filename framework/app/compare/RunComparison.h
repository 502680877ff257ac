// RunComparison: a whole ghost-compare run after its options are parsed: the checks before anything renders (graphs,
// scenes, writable outputs), the comparison, and its files in --out: results.json, results.csv, the plots,
// report.md and report.html. ghost-compare and the Python module (ghost.compare) both run it.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "CompareOptions.h"
#include "core/PropertyOverride.h"

namespace ghost::compare {

struct ComparisonOutcome {
    nlohmann::json results;  // what results.json holds
    std::string summary;     // the summary table (plain text markers), as ghost-compare prints it
    bool plotted = false;    // the plots were drawn (matplotlib was found)
};

// `requirePlots`: fail before rendering when no Python has matplotlib (ghost-compare); otherwise the report goes
// without its plots. `o.cacheDir` "" means the build's reference cache.
ComparisonOutcome runComparison(CompareOptions o, const std::vector<PropertyOverride>& overrides,
                                const std::string& commit, bool requirePlots = true);

}  // namespace ghost::compare
