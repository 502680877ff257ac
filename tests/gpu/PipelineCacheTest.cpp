// The device's pipeline cache on disk: a saved file loads back with its pipelines' keys and the driver's data;
// a corrupt, truncated or foreign file is ignored with a warning naming the file and the reason, and the cache
// still works (and the next save replaces the bad file).
#include <gtest/gtest.h>

#include "GpuTestEnv.h"
#include "core/File.h"
#include "gpu/ComputePipeline.h"
#include "gpu/PipelineCache.h"

using namespace ghost;
using namespace ghost::test;
namespace fs = std::filesystem;

namespace {
std::vector<uint8_t> fileBytes(const fs::path& p) { return readBinaryFile(p); }
}  // namespace

TEST_F(GpuTest, PipelineCacheFileRoundTrips) {
    const fs::path dir = tempDir("pipeline_cache_roundtrip");
    const auto& identity = device->pipelineCache().identity();
    std::vector<uint8_t> savedData;
    {
        gpu::PipelineCache cache(device->vkDevice(), identity, dir);
        EXPECT_FALSE(cache.loadedFromFile());  // no file yet: not an error
        EXPECT_TRUE(cache.rejection().empty());
        cache.remember(11);
        cache.remember(22);
        cache.save();
        ASSERT_TRUE(fs::is_regular_file(dir / identity.fileName()));
        std::set<uint64_t> keys;
        EXPECT_EQ(gpu::PipelineCache::parse(fileBytes(cache.file()), identity, keys, savedData), "");
        EXPECT_EQ(keys, (std::set<uint64_t>{11, 22}));
        EXPECT_GE(savedData.size(), size_t(16 + VK_UUID_SIZE));  // at least the driver's header
    }
    testing::internal::CaptureStderr();
    gpu::PipelineCache again(device->vkDevice(), identity, dir);
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_TRUE(again.loadedFromFile()) << again.rejection();
    EXPECT_TRUE(err.empty()) << err;
    EXPECT_TRUE(again.knows(11));
    EXPECT_TRUE(again.knows(22));
    EXPECT_FALSE(again.knows(33));
    // Saving again keeps the same content (the driver data went through vkCreatePipelineCache and back).
    again.save();
    std::set<uint64_t> keys;
    std::vector<uint8_t> data;
    EXPECT_EQ(gpu::PipelineCache::parse(fileBytes(again.file()), identity, keys, data), "");
    EXPECT_EQ(keys, (std::set<uint64_t>{11, 22}));
    EXPECT_EQ(data, savedData);
}

TEST_F(GpuTest, PipelinesBuiltOnTheDeviceAreRemembered) {
    auto p = gpu::ComputePipeline::create(device, {testShaderDir() / "chain.comp"});
    EXPECT_TRUE(device->pipelineCache().knows(p->cacheKey()));
    EXPECT_NE(p->vkPipeline(), VK_NULL_HANDLE);
    // Inside a batch the driver's pipeline waits for finish(), which builds it.
    gpu::PipelineBatch batch(device, "test batch");
    auto q = gpu::ComputePipeline::create(device, {testShaderDir() / "busy.comp"});
    EXPECT_EQ(q->pipelineCreateMs(), 0.0);
    const auto stats = batch.finish();
    EXPECT_EQ(stats.pipelines, 1u);
    EXPECT_GT(q->pipelineCreateMs(), 0.0);
    EXPECT_TRUE(device->pipelineCache().knows(q->cacheKey()));
    EXPECT_NE(q->vkPipeline(), VK_NULL_HANDLE);
}

TEST_F(GpuTest, CorruptPipelineCacheFileIsIgnoredWithAWarning) {
    const fs::path dir = tempDir("pipeline_cache_corrupt");
    const auto& identity = device->pipelineCache().identity();
    const fs::path file = dir / identity.fileName();
    std::vector<uint8_t> good;
    {
        gpu::PipelineCache cache(device->vkDevice(), identity, dir);
        cache.remember(5);
        cache.save();
        good = fileBytes(file);
    }
    gpu::PipelineCacheIdentity other = identity;
    other.deviceId ^= 0x1234;
    std::vector<uint8_t> flipped = good;
    flipped.back() ^= 0xff;  // the driver data's last byte
    struct Case {
        const char* what;
        std::vector<uint8_t> bytes;
        const char* reason;
    };
    const std::vector<Case> cases = {
        {"garbage", std::vector<uint8_t>(100, 0xab), "bad magic"},
        {"empty", {}, "bad magic"},
        {"truncated", std::vector<uint8_t>(good.begin(), good.end() - 7), "truncated"},
        {"flipped byte", flipped, "hash mismatch"},
        {"another device", gpu::PipelineCache::serialize(other, {5}, {}), "another device or driver"},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.what);
        writeBinaryFileAtomic(file, c.bytes.data(), c.bytes.size());
        testing::internal::CaptureStderr();
        gpu::PipelineCache cache(device->vkDevice(), identity, dir);
        const std::string err = testing::internal::GetCapturedStderr();
        EXPECT_FALSE(cache.loadedFromFile());
        EXPECT_NE(cache.rejection().find(c.reason), std::string::npos) << cache.rejection();
        EXPECT_NE(err.find("warning: pipeline cache '" + file.string() + "'"), std::string::npos) << err;
        EXPECT_NE(err.find("ignored"), std::string::npos) << err;
        EXPECT_FALSE(cache.knows(5));
        EXPECT_NE(cache.handle(), VK_NULL_HANDLE);
        // The next save replaces the bad file with a good one.
        cache.remember(6);
        cache.save();
        gpu::PipelineCache reloaded(device->vkDevice(), identity, dir);
        EXPECT_TRUE(reloaded.loadedFromFile()) << reloaded.rejection();
        EXPECT_TRUE(reloaded.knows(6));
    }
    // The driver's own header naming another vendor: our hash is right, the data is still refused.
    std::set<uint64_t> keys;
    std::vector<uint8_t> driverData, data;
    ASSERT_EQ(gpu::PipelineCache::parse(good, identity, keys, driverData), "");
    ASSERT_GE(driverData.size(), size_t(12));
    driverData[8] ^= 0x55;  // VkPipelineCacheHeaderVersionOne::vendorID
    const auto foreign = gpu::PipelineCache::serialize(identity, {5}, driverData);
    EXPECT_NE(gpu::PipelineCache::parse(foreign, identity, keys, data).find("belongs to another device"),
              std::string::npos);
}
