// GpuTestEnv: the one device every GPU test uses: whatever is present (lavapipe in CI), validation and
// synchronization validation on. GpuTest checks that a test produced no validation message.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "gpu/Gpu.h"

#include <cstring>
#include <functional>

namespace ghost::test {

gpu::DevicePtr gpuDevice();
std::filesystem::path testShaderDir();
std::filesystem::path tempDir(const std::string& name);

// Typed buffers on gpuDevice(): an input filled with `data`, an output of `bytes` (at least 16 bytes each, so an
// empty one still binds), and the first `count` elements of a buffer read back.
template <typename T>
gpu::BufferPtr toGpu(const std::vector<T>& data, const std::string& name) {
    auto b = gpuDevice()->createBuffer({std::max<uint64_t>(16, data.size() * sizeof(T)), gpu::MemoryType::DeviceLocal, name});
    if (!data.empty()) gpuDevice()->upload(*b, data.data(), data.size() * sizeof(T));
    return b;
}

inline gpu::BufferPtr outputBuffer(uint64_t bytes, const std::string& name) {
    return gpuDevice()->createBuffer({std::max<uint64_t>(16, bytes), gpu::MemoryType::DeviceLocal, name});
}

template <typename T>
std::vector<T> fromGpu(const gpu::BufferPtr& b, size_t count) {
    std::vector<uint8_t> bytes = gpuDevice()->readback(*b);
    std::vector<T> out(count);
    std::memcpy(out.data(), bytes.data(), count * sizeof(T));
    return out;
}

class GpuTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;
    gpu::DevicePtr device;
    uint64_t validationAtStart = 0;
    bool expectValidationMessages = false;
};

}  // namespace ghost::test
