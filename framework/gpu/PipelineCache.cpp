#include "gpu/PipelineCache.h"

#include <cstdio>

#include "core/ByteStream.h"
#include "core/File.h"
#include "core/Hash.h"
#include "core/Log.h"
#include "gpu/Vk.h"

namespace ghost::gpu {

namespace fs = std::filesystem;

namespace {

constexpr uint32_t kMagic = 0x43505647;  // "GVPC"
constexpr uint32_t kFormat = 1;
constexpr uint32_t kMaxKeys = 1u << 20;

void writeIdentity(ByteWriter& w, const PipelineCacheIdentity& id) {
    w.u32(id.vendorId);
    w.u32(id.deviceId);
    w.u32(id.driverVersion);
    w.raw(id.uuid.data(), id.uuid.size());
    w.u64(id.driverInfoHash);
}

PipelineCacheIdentity readIdentity(ByteReader& r) {
    PipelineCacheIdentity id;
    id.vendorId = r.u32();
    id.deviceId = r.u32();
    id.driverVersion = r.u32();
    r.raw(id.uuid.data(), id.uuid.size());
    id.driverInfoHash = r.u64();
    return id;
}

std::string hexOf(const uint8_t* bytes, size_t n) {
    std::string s;
    char buf[3];
    for (size_t i = 0; i < n; ++i) {
        std::snprintf(buf, sizeof(buf), "%02x", bytes[i]);
        s += buf;
    }
    return s;
}

std::string describe(const PipelineCacheIdentity& id) {
    char buf[96];
    std::snprintf(buf, sizeof(buf), "vendor 0x%x, device 0x%x, driver 0x%x, uuid ", id.vendorId, id.deviceId,
                  id.driverVersion);
    char info[32];
    std::snprintf(info, sizeof(info), ", driver info %016llx", static_cast<unsigned long long>(id.driverInfoHash));
    return buf + hexOf(id.uuid.data(), id.uuid.size()) + info;
}

// The driver's own header (VkPipelineCacheHeaderVersionOne) must name this device; a driver would refuse the
// data otherwise, but not every driver says so.
std::string checkDriverHeader(const std::vector<uint8_t>& data, const PipelineCacheIdentity& id) {
    if (data.empty()) return "";
    if (data.size() < 16 + VK_UUID_SIZE) return "the driver data is shorter than its header";
    ByteReader r{data};
    const uint32_t headerSize = r.u32();
    const uint32_t version = r.u32();
    PipelineCacheIdentity header;
    header.vendorId = r.u32();
    header.deviceId = r.u32();
    r.raw(header.uuid.data(), header.uuid.size());
    if (headerSize < 16 + VK_UUID_SIZE || headerSize > data.size()) return "the driver data's header size is wrong";
    if (version != VK_PIPELINE_CACHE_HEADER_VERSION_ONE) return "the driver data's header version is unknown";
    if (header.vendorId != id.vendorId || header.deviceId != id.deviceId || header.uuid != id.uuid)
        return "the driver data belongs to another device";
    return "";
}

}  // namespace

std::string PipelineCacheIdentity::fileName() const {
    char buf[64];
    std::snprintf(buf, sizeof(buf), "pipelines-%x-%x-%x-", vendorId, deviceId, driverVersion);
    char info[24];
    std::snprintf(info, sizeof(info), "-%016llx.bin", static_cast<unsigned long long>(driverInfoHash));
    return buf + hexOf(uuid.data(), uuid.size()) + info;
}

std::vector<uint8_t> PipelineCache::serialize(const PipelineCacheIdentity& identity, const std::set<uint64_t>& keys,
                                              const std::vector<uint8_t>& data) {
    ByteWriter w;
    w.u32(kMagic);
    w.u32(kFormat);
    writeIdentity(w, identity);
    w.u32(uint32_t(keys.size()));
    for (uint64_t k : keys) w.u64(k);
    w.u64(data.size());
    w.u64(Hasher().add(data.data(), data.size()).value());
    w.raw(data.data(), data.size());
    return w.bytes;
}

std::string PipelineCache::parse(const std::vector<uint8_t>& bytes, const PipelineCacheIdentity& identity,
                                 std::set<uint64_t>& keys, std::vector<uint8_t>& data) {
    ByteReader r{bytes};
    const uint32_t magic = r.u32();
    const uint32_t format = r.u32();
    if (!r.ok || magic != kMagic) return "not a pipeline cache file (bad magic number)";
    if (format != kFormat) return "cache format " + std::to_string(format) + ", expected " + std::to_string(kFormat);
    const PipelineCacheIdentity stored = readIdentity(r);
    if (!r.ok) return "truncated header";
    if (!(stored == identity))
        return "written for another device or driver (" + describe(stored) + "; this one: " + describe(identity) + ")";
    const uint32_t count = r.u32();
    if (!r.ok || count > kMaxKeys || size_t(count) * 8 > r.remaining()) return "truncated or corrupt key list";
    std::set<uint64_t> k;
    for (uint32_t i = 0; i < count; ++i) k.insert(r.u64());
    const uint64_t size = r.u64();
    const uint64_t hash = r.u64();
    if (!r.ok || size != r.remaining()) return "truncated or corrupt driver data (size does not match the file)";
    std::vector<uint8_t> d(size);
    r.raw(d.data(), d.size());
    if (Hasher().add(d.data(), d.size()).value() != hash) return "corrupt driver data (hash mismatch)";
    if (std::string why = checkDriverHeader(d, identity); !why.empty()) return why;
    keys = std::move(k);
    data = std::move(d);
    return "";
}

PipelineCache::PipelineCache(VkDevice device, const PipelineCacheIdentity& identity, fs::path dir)
    : mDevice(device), mIdentity(identity) {
    std::vector<uint8_t> data;
    if (!dir.empty()) {
        mFile = dir / identity.fileName();
        std::error_code ec;
        if (fs::is_regular_file(mFile, ec)) {
            try {
                mRejection = parse(readBinaryFile(mFile), identity, mKeys, data);
            } catch (const Error& e) {
                mRejection = e.what();
            }
            mLoaded = mRejection.empty();
            if (!mLoaded) {
                log::warn("pipeline cache '", mFile.string(), "': ", mRejection, "; ignored (kernels compile anew)");
                mKeys.clear();
                data.clear();
            }
        }
    }
    VkPipelineCacheCreateInfo ci{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
    ci.initialDataSize = data.size();
    ci.pInitialData = data.empty() ? nullptr : data.data();
    VkResult r = vkCreatePipelineCache(mDevice, &ci, nullptr, &mCache);
    if (r != VK_SUCCESS && !data.empty()) {
        // The driver refused data that passed our checks: start empty rather than fail.
        log::warn("pipeline cache '", mFile.string(), "': the driver refused its data (", vkResultName(r),
                  "); ignored (kernels compile anew)");
        mLoaded = false;
        mRejection = std::string("the driver refused the data (") + vkResultName(r) + ")";
        mKeys.clear();
        ci.initialDataSize = 0;
        ci.pInitialData = nullptr;
        r = vkCreatePipelineCache(mDevice, &ci, nullptr, &mCache);
    }
    VK_CHECK(r);
}

PipelineCache::~PipelineCache() {
    if (mCache) vkDestroyPipelineCache(mDevice, mCache, nullptr);
}

bool PipelineCache::knows(uint64_t key) const {
    std::lock_guard lock(mMutex);
    return mKeys.count(key) > 0;
}

void PipelineCache::remember(uint64_t key) {
    std::lock_guard lock(mMutex);
    mKeys.insert(key);
}

size_t PipelineCache::knownCount() const {
    std::lock_guard lock(mMutex);
    return mKeys.size();
}

std::vector<uint8_t> PipelineCache::driverData() const {
    size_t size = 0;
    VK_CHECK(vkGetPipelineCacheData(mDevice, mCache, &size, nullptr));
    std::vector<uint8_t> data(size);
    if (size) VK_CHECK(vkGetPipelineCacheData(mDevice, mCache, &size, data.data()));
    data.resize(size);
    return data;
}

void PipelineCache::save() {
    if (mFile.empty()) return;
    try {
        // Another process may have saved since we loaded: keep its pipelines too.
        std::error_code ec;
        if (fs::is_regular_file(mFile, ec)) {
            std::set<uint64_t> theirKeys;
            std::vector<uint8_t> theirData;
            if (parse(readBinaryFile(mFile), mIdentity, theirKeys, theirData).empty()) {
                {
                    std::lock_guard lock(mMutex);
                    mKeys.insert(theirKeys.begin(), theirKeys.end());
                }
                VkPipelineCacheCreateInfo ci{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
                ci.initialDataSize = theirData.size();
                ci.pInitialData = theirData.empty() ? nullptr : theirData.data();
                VkPipelineCache theirs = VK_NULL_HANDLE;
                if (vkCreatePipelineCache(mDevice, &ci, nullptr, &theirs) == VK_SUCCESS) {
                    vkMergePipelineCaches(mDevice, mCache, 1, &theirs);
                    vkDestroyPipelineCache(mDevice, theirs, nullptr);
                }
            }
        }
        std::set<uint64_t> keys;
        {
            std::lock_guard lock(mMutex);
            keys = mKeys;
        }
        const std::vector<uint8_t> bytes = serialize(mIdentity, keys, driverData());
        ensureDirectory(mFile.parent_path());
        writeBinaryFileAtomic(mFile, bytes.data(), bytes.size());
    } catch (const Error& e) {
        log::warn("pipeline cache '", mFile.string(), "': not saved: ", e.what());
    }
}

}  // namespace ghost::gpu
