// GpuTestEnv: the one device every GPU test uses: whatever is present (lavapipe in CI), validation and
// synchronization validation on. GpuTest checks that a test produced no validation message.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

#include "gpu/Gpu.h"

#include <cstring>
#include <functional>

namespace ghost::test {

gpu::DevicePtr gpuDevice();
std::filesystem::path testShaderDir();
std::filesystem::path tempDir(const std::string& name);

class GpuTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;
    gpu::DevicePtr device;
    uint64_t validationAtStart = 0;
    bool expectValidationMessages = false;
};

}  // namespace ghost::test
