// File helpers: whole-file reads and writes that fail with the path in the message.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace ghost {

std::string readTextFile(const std::filesystem::path& path);
std::vector<uint8_t> readBinaryFile(const std::filesystem::path& path);
// Writes through a temporary file and a rename, so readers never see a half-written file.
void writeBinaryFileAtomic(const std::filesystem::path& path, const void* data, size_t size);
void writeTextFile(const std::filesystem::path& path, const std::string& text);
// Creates the directory (and parents) if needed; fails with the path when it cannot.
void ensureDirectory(const std::filesystem::path& dir);

}  // namespace ghost
