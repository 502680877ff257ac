#include "RunProgram.h"

#include <sys/wait.h>

#include <cstdio>

namespace ghost::test {

ProgramResult runProgram(const std::string& program, const std::string& args) {
    const std::string cmd = program + " " + args + " 2>&1";
    FILE* pipe = popen(cmd.c_str(), "r");
    if (!pipe) return {-1, "popen failed for: " + cmd};
    std::string out;
    char buf[4096];
    while (size_t n = fread(buf, 1, sizeof(buf), pipe)) out.append(buf, n);
    const int status = pclose(pipe);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace ghost::test
