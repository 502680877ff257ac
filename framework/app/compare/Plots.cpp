#include "Plots.h"

#include <cstdlib>

#include "core/Error.h"

namespace ghost::compare {

namespace {
std::string quoted(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}
}  // namespace

std::string findPlotPython() {
    for (const char* python : {"/usr/bin/python3", "python3"}) {
        const std::string cmd = std::string(python) + " -c 'import matplotlib' > /dev/null 2>&1";
        if (std::system(cmd.c_str()) == 0) return python;
    }
    fail(
        "ghost-compare: the report's plots need matplotlib: neither /usr/bin/python3 nor python3 can import it "
        "(install Debian's python3-matplotlib: scripts/install-deps.sh)");
}

void drawPlots(const std::string& python, const std::filesystem::path& results, const std::filesystem::path& dir) {
    const std::string script = std::string(GHOST_SOURCE_DIR) + "/framework/app/compare/plot_results.py";
    const std::string cmd = python + " " + quoted(script) + " " + quoted(results.string()) + " " + quoted(dir.string());
    const int rc = std::system(cmd.c_str());
    if (rc != 0) fail(script, " failed (exit status ", rc, ") on ", results.string());
}

}  // namespace ghost::compare
