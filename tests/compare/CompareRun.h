// CompareRun: what the ghost-compare tests share: running the program, a tiny comparison on the default scene
// (16x16, 2 frames, a reference EXR the test writes), and reading its results.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "RunProgram.h"

namespace ghost::test {

ProgramResult runCompare(const std::string& args);
std::string defaultScene();
// A constant-grey 16x16 reference EXR in dir; returns its path.
std::filesystem::path writeGreyReference(const std::filesystem::path& dir, uint32_t size, float value);
// ghost-compare on the default scene, 16x16, 2 frames, equal frames, the grey reference, into dir/out.
ProgramResult runTinyComparison(const std::filesystem::path& dir, const std::string& extra = "");
nlohmann::json readResults(const std::filesystem::path& out);

}  // namespace ghost::test
