#include "GpuTestEnv.h"

#include <unistd.h>

#include "core/Log.h"

namespace ghost::test {

namespace fs = std::filesystem;

gpu::DevicePtr gpuDevice() {
    static gpu::DevicePtr device = [] {
        gpu::DeviceDesc desc;
        desc.validation = true;
        desc.quiet = true;
        auto d = gpu::Device::create(desc);
        std::printf("[ GPU      ] tests run on: %s (validation and synchronization validation on)\n",
                    d->info().summary().c_str());
        return d;
    }();
    return device;
}

fs::path testShaderDir() { return fs::path(GHOST_SOURCE_DIR) / "tests/gpu/shaders"; }

fs::path tempDir(const std::string& name) {
    fs::path d = fs::temp_directory_path() / ("ghost_test_" + std::to_string(::getpid())) / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

void GpuTest::SetUp() {
    device = gpuDevice();
    validationAtStart = device->validationMessageCount();
}

void GpuTest::TearDown() {
    device->waitIdle();
    if (expectValidationMessages) return;
    auto stats = device->validationStats();
    std::string recent;
    for (const auto& m : stats.recent) recent += "\n  " + m;
    EXPECT_EQ(stats.messages, validationAtStart) << "validation messages during the test:" << recent;
}

}  // namespace ghost::test
