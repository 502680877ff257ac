// File helpers: whole-file reads and writes that fail with the path in the message.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace ghost {

std::string readTextFile(const std::filesystem::path& path);
std::vector<uint8_t> readBinaryFile(const std::filesystem::path& path);
// Publishes `path` whole or not at all: `write` writes a unique temporary beside it (".<name>.tmp-<pid>-<n>", in
// the same folder so that the rename is atomic), which is then renamed over `path`. A reader sees the old file or
// the whole new one; a writer killed midway leaves the old file and a stray temporary; of concurrent writers of one
// path the last rename wins. Parent folders are created. A path that exists and is not a regular file (/dev/null,
// a FIFO) is written in place; a symbolic link's target is replaced, not the link. Errors name `path`.
// For tests, GHOST_PAUSE_BEFORE_PUBLISH=MS[:TEXT] waits MS milliseconds between writing the temporary and the
// rename (only for paths containing TEXT when given), after printing "pausing before publishing '<path>'".
void writeFileAtomic(const std::filesystem::path& path, const std::function<void(const std::filesystem::path& tmp)>& write);
// Both write through writeFileAtomic.
void writeBinaryFileAtomic(const std::filesystem::path& path, const void* data, size_t size);
void writeTextFile(const std::filesystem::path& path, const std::string& text);
// Fails naming `what` and `path` when a file could not be created there (its folder cannot be made or is not
// writable, or the path is a folder), by creating and removing a probe: it leaves nothing behind, not even the
// folders it made. What an option that names an output checks at start.
void checkWritable(const std::filesystem::path& path, const std::string& what);
// Creates the directory (and parents) if needed; fails with the path when it cannot.
void ensureDirectory(const std::filesystem::path& dir);

}  // namespace ghost
