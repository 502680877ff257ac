#include "File.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

#include "Error.h"

namespace ghost {

namespace fs = std::filesystem;

std::string readTextFile(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) fail("cannot open '", path.string(), "': ", std::strerror(errno));
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::vector<uint8_t> readBinaryFile(const fs::path& path) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) fail("cannot open '", path.string(), "': ", std::strerror(errno));
    std::streamsize size = in.tellg();
    in.seekg(0);
    std::vector<uint8_t> data(static_cast<size_t>(size));
    if (size > 0 && !in.read(reinterpret_cast<char*>(data.data()), size)) fail("cannot read '", path.string(), "'");
    return data;
}

namespace {

// GHOST_PAUSE_BEFORE_PUBLISH=MS[:TEXT] (see File.h).
void pauseBeforePublishing(const fs::path& path) {
    const char* env = std::getenv("GHOST_PAUSE_BEFORE_PUBLISH");
    if (!env || !*env) return;
    const std::string spec = env;
    const size_t colon = spec.find(':');
    if (colon != std::string::npos && path.string().find(spec.substr(colon + 1)) == std::string::npos) return;
    const long ms = std::strtol(spec.c_str(), nullptr, 10);
    if (ms <= 0) return;
    std::fprintf(stderr, "pausing before publishing '%s' (GHOST_PAUSE_BEFORE_PUBLISH)\n", path.string().c_str());
    std::fflush(stderr);
    std::this_thread::sleep_for(std::chrono::milliseconds(ms));
}

fs::path uniqueTemporaryBeside(const fs::path& path) {
    static std::atomic<uint64_t> counter{0};
    static const uint64_t salt = std::random_device{}();
    const uint64_t n = counter.fetch_add(1) + (salt << 20);
    char suffix[64];
    std::snprintf(suffix, sizeof(suffix), ".tmp-%ld-%llx", long(::getpid()), static_cast<unsigned long long>(n));
    return path.parent_path() / ("." + path.filename().string() + suffix);
}

}  // namespace

void writeFileAtomic(const fs::path& pathIn, const std::function<void(const fs::path& tmp)>& write) {
    std::error_code ec;
    fs::path path = pathIn;
    if (fs::is_symlink(path, ec)) path = fs::weakly_canonical(path, ec);
    if (fs::exists(path, ec) && !fs::is_regular_file(path, ec)) {
        if (fs::is_directory(path, ec)) fail("cannot write '", pathIn.string(), "': it is a folder");
        write(path);  // a device or FIFO: nothing to replace
        return;
    }
    if (path.has_parent_path()) ensureDirectory(path.parent_path());
    const fs::path tmp = uniqueTemporaryBeside(path);
    try {
        write(tmp);
    } catch (...) {
        fs::remove(tmp, ec);
        throw;
    }
    pauseBeforePublishing(path);
    fs::rename(tmp, path, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(tmp, ignored);
        fail("cannot write '", pathIn.string(), "': renaming its temporary into place failed: ", ec.message());
    }
}

void writeBinaryFileAtomic(const fs::path& path, const void* data, size_t size) {
    writeFileAtomic(path, [&](const fs::path& tmp) {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) fail("cannot write '", path.string(), "': ", std::strerror(errno));
        out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
        out.close();
        if (!out) fail("cannot write '", path.string(), "' (disk full?)");
    });
}

void writeTextFile(const fs::path& path, const std::string& text) { writeBinaryFileAtomic(path, text.data(), text.size()); }

void checkWritable(const fs::path& path, const std::string& what) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) fail(what, ": cannot write '", path.string(), "': it is a folder");
    // The folders that do not exist yet are made for the probe and removed after it.
    std::vector<fs::path> made;
    for (fs::path dir = path.parent_path(); !dir.empty() && !fs::exists(dir, ec); dir = dir.parent_path()) {
        made.push_back(dir);
        if (dir == dir.parent_path()) break;
    }
    auto cleanUp = [&] {
        std::error_code ignored;
        for (const fs::path& dir : made) fs::remove(dir, ignored);  // deepest first
    };
    try {
        if (path.has_parent_path()) ensureDirectory(path.parent_path());
        const fs::path probe = uniqueTemporaryBeside(path);
        if (!std::ofstream(probe, std::ios::binary))
            fail("cannot write '", path.string(), "': ", std::strerror(errno));
        fs::remove(probe, ec);
    } catch (const Error& e) {
        cleanUp();
        fail(what, ": ", e.what());
    }
    cleanUp();
}

void ensureDirectory(const fs::path& dir) {
    if (dir.empty()) return;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec && !fs::is_directory(dir, ec)) fail("cannot create directory '", dir.string(), "': ", ec.message());
}

}  // namespace ghost
