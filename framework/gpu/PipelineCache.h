// PipelineCache: the device's VkPipelineCache, persisted next to the SPIR-V cache (<shader cache>/pipelines/), one
// file per device and driver: pipelines-<vendor>-<device>-<driver version>-<pipelineCacheUUID>-<driver info
// hash>.bin. The driver's name and version string are in the key because some drivers do not vary the other
// fields with the release (lavapipe 22.3 reports driver version 1 and the UUID bytes "val-%s"). The file holds its own
// header (magic, format, the same identity, the data's size and hash), the keys of every pipeline built on this
// device before (so a program can say "compiling N kernels" only when they are new), and the driver's cache data.
// A file that is corrupt, truncated, from another device or driver, or whose data the driver's own header
// disowns is ignored with a warning naming the file and the reason: kernels then compile anew, nothing fails.
// save() merges with what another process may have written meanwhile and replaces the file atomically.
//
// Drivers differ in what the data buys: a GPU driver keeps compiled pipelines in it; Mesa's lavapipe 22.3 keeps
// only the 32-byte header and relies on Mesa's own disk cache (MESA_SHADER_CACHE_DIR) for the LLVM code.
#pragma once

#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <set>
#include <string>
#include <vector>

namespace ghost::gpu {

struct PipelineCacheIdentity {
    uint32_t vendorId = 0, deviceId = 0, driverVersion = 0;
    std::array<uint8_t, VK_UUID_SIZE> uuid{};
    uint64_t driverInfoHash = 0;  // of VkPhysicalDeviceDriverProperties' driverName and driverInfo
    // "pipelines-10005-0-1-<32 hex digits>-<16 hex digits>.bin"
    std::string fileName() const;
    bool operator==(const PipelineCacheIdentity&) const = default;
};

class PipelineCache {
public:
    // dir "" keeps the cache in memory only (nothing is read or written).
    PipelineCache(VkDevice device, const PipelineCacheIdentity& identity, std::filesystem::path dir);
    ~PipelineCache();
    PipelineCache(const PipelineCache&) = delete;
    PipelineCache& operator=(const PipelineCache&) = delete;

    VkPipelineCache handle() const { return mCache; }
    const PipelineCacheIdentity& identity() const { return mIdentity; }
    const std::filesystem::path& file() const { return mFile; }
    // The file existed and was accepted.
    bool loadedFromFile() const { return mLoaded; }
    // Why the file was ignored ("" when it was accepted or absent).
    const std::string& rejection() const { return mRejection; }

    // Whether a pipeline with this key was built on this device before (in this process or a saved one).
    bool knows(uint64_t pipelineKey) const;
    void remember(uint64_t pipelineKey);
    size_t knownCount() const;

    // Writes the file (atomically; a failure is a warning). Does nothing without a directory.
    void save();

    // The file's bytes for the given driver data and keys, and their parse: parse() returns the reason a file is
    // refused ("" when accepted) and fills `keys` and `data`. Public for the tests.
    static std::vector<uint8_t> serialize(const PipelineCacheIdentity& identity, const std::set<uint64_t>& keys,
                                          const std::vector<uint8_t>& data);
    static std::string parse(const std::vector<uint8_t>& bytes, const PipelineCacheIdentity& identity,
                             std::set<uint64_t>& keys, std::vector<uint8_t>& data);

private:
    std::vector<uint8_t> driverData() const;

    VkDevice mDevice;
    PipelineCacheIdentity mIdentity;
    std::filesystem::path mFile;
    VkPipelineCache mCache = VK_NULL_HANDLE;
    bool mLoaded = false;
    std::string mRejection;
    mutable std::mutex mMutex;
    std::set<uint64_t> mKeys;
};

}  // namespace ghost::gpu
