// Buffer: a Vulkan buffer with its own memory. DeviceLocal buffers are filled by copies; Upload buffers are
// host-visible and persistently mapped for CPU writes; Readback buffers are host-visible for CPU reads.
// Every buffer can be a storage buffer, a uniform buffer and a copy source or destination.
#pragma once

#include <cstdint>
#include <string>

#include "gpu/Resource.h"

namespace ghost::gpu {

enum class MemoryType { DeviceLocal, Upload, Readback };

struct BufferDesc {
    uint64_t size = 0;
    MemoryType memory = MemoryType::DeviceLocal;
    std::string name;
};

class Buffer : public Resource {
public:
    Buffer(std::shared_ptr<Device> device, const BufferDesc& desc);
    ~Buffer() override;
    Buffer(const Buffer&) = delete;
    Buffer& operator=(const Buffer&) = delete;

    uint64_t size() const { return mDesc.size; }
    MemoryType memoryType() const { return mDesc.memory; }
    // Host pointer of an Upload or Readback buffer (asserts on DeviceLocal).
    void* mapped() const;
    // Copies into an Upload buffer (or a device-local one that happens to be host-visible).
    void write(const void* data, uint64_t size, uint64_t offset = 0);

    VkBuffer vkBuffer() const { return mBuffer; }

private:
    BufferDesc mDesc;
    VkBuffer mBuffer = VK_NULL_HANDLE;
    VkDeviceMemory mMemory = VK_NULL_HANDLE;
    void* mMapped = nullptr;
};

}  // namespace ghost::gpu
