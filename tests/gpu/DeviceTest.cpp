#include "GpuTestEnv.h"
#include "core/Error.h"

using namespace ghost;
using namespace ghost::test;

TEST(Device, ListsAtLeastOneDevice) {
    auto devices = gpu::Device::listDevices();
    ASSERT_FALSE(devices.empty());
    bool found = false;
    for (const auto& d : devices) found |= d.find(gpuDevice()->info().name) != std::string::npos;
    EXPECT_TRUE(found) << "the chosen device is not in the list";
}

TEST(Device, ReportsNameDriverAndLimits) {
    const auto& info = gpuDevice()->info();
    EXPECT_FALSE(info.name.empty());
    EXPECT_FALSE(info.driverName.empty());
    EXPECT_GT(info.maxStorageBufferRange, 0u);
    EXPECT_NE(info.summary().find(info.name), std::string::npos);
}

TEST(Device, FilterThatMatchesNothingListsTheDevices) {
    gpu::DeviceDesc desc;
    desc.nameFilter = "no-such-gpu-xyz";
    desc.quiet = true;
    try {
        gpu::Device::create(desc);
        FAIL() << "expected an error";
    } catch (const Error& e) {
        std::string msg = e.what();
        EXPECT_NE(msg.find("no-such-gpu-xyz"), std::string::npos) << msg;
        EXPECT_NE(msg.find(gpuDevice()->info().name), std::string::npos) << msg;
    }
}

TEST(Device, FilterPicksByCaseInsensitiveSubstring) {
    const std::string name = gpuDevice()->info().name;
    std::string upper = name.substr(0, 4);
    for (auto& c : upper) c = char(std::toupper(static_cast<unsigned char>(c)));
    gpu::DeviceDesc desc;
    desc.nameFilter = upper;
    desc.quiet = true;
    auto d = gpu::Device::create(desc);
    EXPECT_EQ(d->info().name.substr(0, 4), name.substr(0, 4));
}

class Resources : public GpuTest {};

TEST_F(Resources, BufferUploadReadbackRoundTrip) {
    std::vector<uint32_t> data(1000);
    for (size_t i = 0; i < data.size(); ++i) data[i] = uint32_t(i * 2654435761u);
    auto buf = device->createBuffer({data.size() * 4, gpu::MemoryType::DeviceLocal, "roundtrip"});
    device->upload(*buf, data.data(), data.size() * 4);
    auto back = device->readback(*buf);
    ASSERT_EQ(back.size(), data.size() * 4);
    EXPECT_EQ(0, std::memcmp(back.data(), data.data(), back.size()));
}

TEST_F(Resources, TextureUploadReadbackAndCopy) {
    gpu::TextureDesc td;
    td.width = 13;
    td.height = 7;
    td.format = gpu::Format::RGBA32Float;
    td.name = "tex";
    auto a = device->createTexture(td);
    td.name = "tex2";
    auto b = device->createTexture(td);
    std::vector<float> texels(13 * 7 * 4);
    for (size_t i = 0; i < texels.size(); ++i) texels[i] = float(i) * 0.25f;
    device->upload(*a, texels.data(), texels.size() * 4);
    auto cmd = device->createCommandList("copy");
    cmd->copyTexture(*a, *b);
    device->submitAndWait(*cmd);
    auto back = device->readback(*b);
    EXPECT_EQ(0, std::memcmp(back.data(), texels.data(), back.size()));
}

TEST_F(Resources, ClearAndFill) {
    auto buf = device->createBuffer({256, gpu::MemoryType::DeviceLocal, "fill"});
    gpu::TextureDesc td;
    td.width = td.height = 4;
    td.format = gpu::Format::R32Uint;
    auto tex = device->createTexture(td);
    auto cmd = device->createCommandList("clear");
    cmd->fillBuffer(*buf, 0xdeadbeefu);
    cmd->clearTextureUint(*tex, {42u, 0, 0, 0});
    device->submitAndWait(*cmd);
    auto b = device->readback(*buf);
    for (size_t i = 0; i < b.size(); i += 4) ASSERT_EQ(*reinterpret_cast<uint32_t*>(&b[i]), 0xdeadbeefu);
    auto t = device->readback(*tex);
    for (size_t i = 0; i < t.size(); i += 4) ASSERT_EQ(*reinterpret_cast<uint32_t*>(&t[i]), 42u);
}

TEST_F(Resources, ZeroSizedResourcesAreClearErrors) {
    EXPECT_THROW(device->createBuffer({0, gpu::MemoryType::DeviceLocal, "empty"}), Error);
    gpu::TextureDesc td;
    td.width = 0;
    EXPECT_THROW(device->createTexture(td), Error);
}
