#include "Log.h"

#include <atomic>
#include <cstdio>
#include <mutex>

namespace ghost::log {

namespace {
std::atomic<Level> gLevel{Level::Info};
std::mutex gMutex;
}  // namespace

void setLevel(Level l) { gLevel = l; }
Level level() { return gLevel; }

void write(Level l, const std::string& message) {
    if (l < gLevel) return;
    static const char* kPrefix[] = {"debug: ", "", "warning: ", "error: "};
    std::lock_guard lock(gMutex);
    std::fprintf(stderr, "%s%s\n", kPrefix[static_cast<int>(l)], message.c_str());
}

}  // namespace ghost::log
