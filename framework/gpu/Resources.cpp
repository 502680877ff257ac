// Buffer, Texture and Sampler creation and destruction.
#include <cstring>

#include "gpu/Buffer.h"
#include "gpu/Device.h"
#include "gpu/Texture.h"
#include "gpu/Vk.h"

namespace ghost::gpu {

namespace {

VkDeviceMemory allocate(Device& device, const VkMemoryRequirements& req, VkMemoryPropertyFlags want,
                        VkMemoryPropertyFlags fallback, const std::string& what) {
    uint32_t type = device.findMemoryType(req.memoryTypeBits, want);
    if (type == UINT32_MAX) type = device.findMemoryType(req.memoryTypeBits, fallback);
    if (type == UINT32_MAX) fail("no suitable memory type for ", what);
    VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    ai.allocationSize = req.size;
    ai.memoryTypeIndex = type;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkResult r = vkAllocateMemory(device.vkDevice(), &ai, nullptr, &memory);
    if (r != VK_SUCCESS) fail("cannot allocate ", req.size, " bytes for ", what, ": ", vkResultName(r));
    return memory;
}

// A failed vkBind*Memory: frees the memory, destroys the object (`destroy`; the destructor does not run for a
// constructor that throws) and fails naming the resource, the bytes asked for and `detail`.
template <class Destroy>
[[noreturn]] void failBind(VkDevice dev, VkDeviceMemory& memory, Destroy destroy, const std::string& what,
                           uint64_t bytes, const std::string& detail, VkResult r) {
    destroy();
    vkFreeMemory(dev, memory, nullptr);
    memory = VK_NULL_HANDLE;
    fail(what, ": cannot bind ", bytes, " bytes (", double(bytes) / 1048576.0, " MiB) of device memory", detail, ": ",
         vkResultName(r));
}

}  // namespace

Buffer::Buffer(std::shared_ptr<Device> device, const BufferDesc& desc) : Resource(std::move(device), desc.name), mDesc(desc) {
    if (desc.size == 0) fail("buffer '", desc.name, "': size must be positive");
    VkBufferCreateInfo bi{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    bi.size = desc.size;
    bi.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT |
               VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    bi.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VkDevice dev = mDevice->vkDevice();
    VK_CHECK(vkCreateBuffer(dev, &bi, nullptr, &mBuffer));
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(dev, mBuffer, &req);
    const std::string what = "buffer '" + desc.name + "'";
    try {
        switch (desc.memory) {
            case MemoryType::DeviceLocal:
                mMemory = allocate(*mDevice, req, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, 0, what);
                break;
            case MemoryType::Upload:
                mMemory = allocate(*mDevice, req, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
                                   VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT, what);
                break;
            case MemoryType::Readback:
                mMemory = allocate(*mDevice, req,
                                   VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT |
                                       VK_MEMORY_PROPERTY_HOST_CACHED_BIT,
                                   VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT, what);
                break;
        }
    } catch (...) {  // the destructor does not run for a constructor that throws
        vkDestroyBuffer(dev, mBuffer, nullptr);
        throw;
    }
    if (VkResult r = vkBindBufferMemory(dev, mBuffer, mMemory, 0); r != VK_SUCCESS)
        failBind(dev, mMemory, [&] { vkDestroyBuffer(dev, mBuffer, nullptr); }, what, desc.size, "", r);
    if (desc.memory != MemoryType::DeviceLocal) VK_CHECK(vkMapMemory(dev, mMemory, 0, VK_WHOLE_SIZE, 0, &mMapped));
    mDevice->setObjectName(uint64_t(mBuffer), VK_OBJECT_TYPE_BUFFER, desc.name);
}

Buffer::~Buffer() {
    VkDevice dev = mDevice->vkDevice();
    if (mMapped) vkUnmapMemory(dev, mMemory);
    vkDestroyBuffer(dev, mBuffer, nullptr);
    vkFreeMemory(dev, mMemory, nullptr);
}

void* Buffer::mapped() const {
    GHOST_ASSERT(mMapped, "buffer '", mName, "' is device-local and has no host pointer");
    return mMapped;
}

void Buffer::write(const void* data, uint64_t size, uint64_t offset) {
    GHOST_ASSERT(offset + size <= mDesc.size, "write past the end of buffer '", mName, "'");
    std::memcpy(static_cast<char*>(mapped()) + offset, data, size);
}

Texture::Texture(std::shared_ptr<Device> device, const TextureDesc& desc)
    : Resource(std::move(device), desc.name), mDesc(desc) {
    if (desc.width == 0 || desc.height == 0 || desc.depth == 0)
        fail("texture '", desc.name, "': size ", desc.width, "x", desc.height, "x", desc.depth, " must be positive");
    if (desc.type == TextureType::Texture2D) mDesc.depth = 1;
    VkImageCreateInfo ii{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    ii.imageType = desc.type == TextureType::Texture3D ? VK_IMAGE_TYPE_3D : VK_IMAGE_TYPE_2D;
    ii.format = toVkFormat(desc.format);
    ii.extent = {mDesc.width, mDesc.height, mDesc.depth};
    ii.mipLevels = 1;
    ii.arrayLayers = 1;
    ii.samples = VK_SAMPLE_COUNT_1_BIT;
    ii.tiling = VK_IMAGE_TILING_OPTIMAL;
    ii.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
               VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    ii.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    ii.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkDevice dev = mDevice->vkDevice();
    VkResult r = vkCreateImage(dev, &ii, nullptr, &mImage);
    if (r != VK_SUCCESS)
        fail("texture '", desc.name, "': cannot create a ", mDesc.width, "x", mDesc.height, "x", mDesc.depth, " ",
             formatName(desc.format), " image (", vkResultName(r), ")");
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(dev, mImage, &req);
    try {
        mMemory = allocate(*mDevice, req, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, 0, "texture '" + desc.name + "'");
    } catch (...) {  // the destructor does not run for a constructor that throws
        vkDestroyImage(dev, mImage, nullptr);
        throw;
    }
    if (VkResult br = vkBindImageMemory(dev, mImage, mMemory, 0); br != VK_SUCCESS)
        failBind(dev, mMemory, [&] { vkDestroyImage(dev, mImage, nullptr); }, "texture '" + desc.name + "'", req.size,
                 " for a " + std::to_string(mDesc.width) + "x" + std::to_string(mDesc.height) + "x" +
                     std::to_string(mDesc.depth) + " " + formatName(desc.format) + " image",
                 br);
    VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    vi.image = mImage;
    vi.viewType = desc.type == TextureType::Texture3D ? VK_IMAGE_VIEW_TYPE_3D : VK_IMAGE_VIEW_TYPE_2D;
    vi.format = ii.format;
    vi.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VK_CHECK(vkCreateImageView(dev, &vi, nullptr, &mView));
    mDevice->setObjectName(uint64_t(mImage), VK_OBJECT_TYPE_IMAGE, desc.name);
    mDevice->setObjectName(uint64_t(mView), VK_OBJECT_TYPE_IMAGE_VIEW, desc.name);
}

Texture::~Texture() {
    VkDevice dev = mDevice->vkDevice();
    vkDestroyImageView(dev, mView, nullptr);
    vkDestroyImage(dev, mImage, nullptr);
    vkFreeMemory(dev, mMemory, nullptr);
}

namespace {
VkSamplerAddressMode toVk(AddressMode m) {
    return m == AddressMode::Repeat ? VK_SAMPLER_ADDRESS_MODE_REPEAT : VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
}
}  // namespace

Sampler::Sampler(std::shared_ptr<Device> device, const SamplerDesc& desc) : mDevice(std::move(device)) {
    VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    si.magFilter = si.minFilter = desc.filter == Filter::Linear ? VK_FILTER_LINEAR : VK_FILTER_NEAREST;
    si.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    si.addressModeU = toVk(desc.addressU);
    si.addressModeV = toVk(desc.addressV);
    si.addressModeW = toVk(desc.addressW);
    si.maxLod = 0.f;
    VK_CHECK(vkCreateSampler(mDevice->vkDevice(), &si, nullptr, &mSampler));
    mDevice->setObjectName(uint64_t(mSampler), VK_OBJECT_TYPE_SAMPLER, desc.name);
}

Sampler::~Sampler() { vkDestroySampler(mDevice->vkDevice(), mSampler, nullptr); }

}  // namespace ghost::gpu
