// ByteStream: the little binary writer and bounds-checked reader of the on-disk caches (SPIR-V, pipelines).
// The reader never reads past its buffer: a short or corrupt file turns `ok` false and yields zeros and empties.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "Hash.h"

namespace ghost {

struct ByteWriter {
    std::vector<uint8_t> bytes;
    void u32(uint32_t v) { raw(&v, 4); }
    void u64(uint64_t v) { raw(&v, 8); }
    void raw(const void* p, size_t n) {
        auto* b = static_cast<const uint8_t*>(p);
        bytes.insert(bytes.end(), b, b + n);
    }
    void str(const std::string& s) {
        u32(uint32_t(s.size()));
        raw(s.data(), s.size());
    }
    void words(const std::vector<uint32_t>& w) {
        u32(uint32_t(w.size()));
        raw(w.data(), w.size() * 4);
    }
    // Appends a content hash of everything written so far: the last thing a self-checking cache file holds.
    void seal() { u64(Hasher().add(bytes.data(), bytes.size()).value()); }
};

// Whether `bytes` ends with the hash of what precedes it (ByteWriter::seal): false for a truncated file or one with
// any byte changed (up to FNV-1a's 2^-64 chance).
inline bool sealIntact(const std::vector<uint8_t>& bytes) {
    if (bytes.size() < 8) return false;
    uint64_t stored = 0;
    std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
    return Hasher().add(bytes.data(), bytes.size() - 8).value() == stored;
}

struct ByteReader {
    const std::vector<uint8_t>& bytes;
    size_t pos = 0;
    bool ok = true;
    bool raw(void* p, size_t n) {
        if (!ok || n > bytes.size() - pos) return ok = false;
        std::memcpy(p, bytes.data() + pos, n);
        pos += n;
        return true;
    }
    uint32_t u32() {
        uint32_t v = 0;
        raw(&v, 4);
        return v;
    }
    uint64_t u64() {
        uint64_t v = 0;
        raw(&v, 8);
        return v;
    }
    std::string str() {
        uint32_t n = u32();
        if (!ok || n > bytes.size() - pos) return ok = false, "";
        std::string s(n, '\0');
        raw(s.data(), n);
        return s;
    }
    std::vector<uint32_t> words() {
        uint32_t n = u32();
        if (!ok || size_t(n) * 4 > bytes.size() - pos) return ok = false, std::vector<uint32_t>{};
        std::vector<uint32_t> w(n);
        raw(w.data(), size_t(n) * 4);
        return w;
    }
    size_t remaining() const { return bytes.size() - pos; }
};

}  // namespace ghost
