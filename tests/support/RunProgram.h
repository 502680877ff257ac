// RunProgram: runs one of the project's programs as a user would, capturing its exit code and its output
// (stdout and stderr together), for end-to-end tests.
#pragma once

#include <string>

namespace ghost::test {

struct ProgramResult {
    int code = -1;
    std::string output;
};

// Runs `program args` through the shell.
ProgramResult runProgram(const std::string& program, const std::string& args);

}  // namespace ghost::test
