// Plots: runs plot_results.py (matplotlib, Debian's python3-matplotlib) on a results.json. The Python that has
// matplotlib is found once before anything renders, so a missing package fails early with what to install.
#pragma once

#include <filesystem>
#include <string>

namespace ghost::compare {

// The interpreter to use (/usr/bin/python3 first: Debian's packages live there); fails naming the package.
std::string findPlotPython();
// Draws the plots of every scene of results.json into dir/<scene>/; fails with the script's exit code.
void drawPlots(const std::string& python, const std::filesystem::path& results, const std::filesystem::path& dir);

}  // namespace ghost::compare
