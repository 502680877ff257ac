#include "File.h"

#include <cstring>
#include <fstream>
#include <random>
#include <sstream>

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

void writeBinaryFileAtomic(const fs::path& path, const void* data, size_t size) {
    std::random_device rd;
    fs::path tmp = path;
    tmp += ".tmp" + std::to_string(rd());
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) fail("cannot write '", tmp.string(), "': ", std::strerror(errno));
        out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
        if (!out) fail("cannot write '", tmp.string(), "'");
    }
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) {
        fs::remove(tmp, ec);
        fail("cannot rename into '", path.string(), "'");
    }
}

void writeTextFile(const fs::path& path, const std::string& text) {
    if (path.has_parent_path()) ensureDirectory(path.parent_path());
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) fail("cannot write '", path.string(), "': ", std::strerror(errno));
    out << text;
    if (!out) fail("cannot write '", path.string(), "'");
}

void ensureDirectory(const fs::path& dir) {
    if (dir.empty()) return;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec && !fs::is_directory(dir)) fail("cannot create directory '", dir.string(), "': ", ec.message());
}

}  // namespace ghost
