// FuzzCommon: what every fuzz target shares. The loaders read files, so an input is written to a file in a
// folder of this process's own (under $TMPDIR) before the loader is called. A ghost::Error is the expected answer
// to bad input; any other exception is reported with its message and aborts, which libFuzzer records as a crash.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>

#include "core/Error.h"
#include "core/Log.h"

namespace ghost::fuzz {

// The folder this process writes its inputs into (made once, removed by the OS's tmp cleaning or by hand).
inline const std::filesystem::path& scratchDir() {
    static const std::filesystem::path dir = [] {
        const char* tmp = std::getenv("TMPDIR");
        std::filesystem::path d = std::filesystem::path(tmp && *tmp ? tmp : "/tmp") /
                                  ("ghost-fuzz-" + std::to_string(::getpid()));
        std::filesystem::create_directories(d);
        return d;
    }();
    return dir;
}

// Writes the input to <scratch>/<name> and returns that path.
inline std::filesystem::path writeInput(const uint8_t* data, size_t size, const std::string& name) {
    const std::filesystem::path path = scratchDir() / name;
    FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) {
        std::perror(path.c_str());
        std::abort();
    }
    if (size && std::fwrite(data, 1, size, f) != size) std::abort();
    std::fclose(f);
    return path;
}

// Warnings (e.g. "not 2:1", "no triangles") would flood the fuzzer's output; keep errors only.
inline void quietLogs() {
    static const bool once = [] {
        log::setLevel(log::Level::Error);
        return true;
    }();
    (void)once;
}

// Runs the loader: ghost::Error is fine, anything else is a finding.
template <typename F>
void expectErrorOrSuccess(F&& load) {
    try {
        load();
    } catch (const ghost::Error&) {
        // bad input, reported properly
    } catch (const std::exception& e) {
        std::fprintf(stderr, "FINDING: uncaught %s: %s\n", typeid(e).name(), e.what());
        std::abort();
    } catch (...) {
        std::fprintf(stderr, "FINDING: uncaught non-std exception\n");
        std::abort();
    }
}

}  // namespace ghost::fuzz
