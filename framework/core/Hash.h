// Hash: a 64-bit FNV-1a hasher for cache keys (SPIR-V cache, resource identity). Not cryptographic.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace ghost {

class Hasher {
public:
    Hasher& add(const void* data, size_t size) {
        auto* p = static_cast<const unsigned char*>(data);
        for (size_t i = 0; i < size; ++i) {
            mState ^= p[i];
            mState *= 1099511628211ull;
        }
        return *this;
    }
    // Strings are length-prefixed so that ("ab","c") and ("a","bc") hash differently.
    Hasher& add(std::string_view s) {
        uint64_t n = s.size();
        add(&n, sizeof(n));
        return add(s.data(), s.size());
    }
    Hasher& add(uint64_t v) { return add(&v, sizeof(v)); }
    uint64_t value() const { return mState; }
    std::string hex() const {
        char buf[17];
        std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(mState));
        return buf;
    }

private:
    uint64_t mState = 14695981039346656037ull;
};

}  // namespace ghost
