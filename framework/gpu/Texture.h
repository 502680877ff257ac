// Texture: a 2D or 3D image with one mip level, usable as a storage image, a sampled image and a copy source
// or destination. CommandList tracks its layout and changes it as the texture is used (see CommandList.h).
#pragma once

#include <cstdint>
#include <string>

#include "gpu/Formats.h"
#include "gpu/Resource.h"

namespace ghost::gpu {

enum class TextureType { Texture2D, Texture3D };

struct TextureDesc {
    TextureType type = TextureType::Texture2D;
    uint32_t width = 1, height = 1, depth = 1;
    Format format = Format::RGBA32Float;
    std::string name;
};

class Texture : public Resource {
public:
    Texture(std::shared_ptr<Device> device, const TextureDesc& desc);
    ~Texture() override;
    Texture(const Texture&) = delete;
    Texture& operator=(const Texture&) = delete;

    const TextureDesc& desc() const { return mDesc; }
    uint32_t width() const { return mDesc.width; }
    uint32_t height() const { return mDesc.height; }
    uint32_t depth() const { return mDesc.depth; }
    Format format() const { return mDesc.format; }
    TextureType type() const { return mDesc.type; }
    uint64_t sizeBytes() const { return uint64_t(mDesc.width) * mDesc.height * mDesc.depth * formatBytes(mDesc.format); }

    VkImage vkImage() const { return mImage; }
    VkImageView vkView() const { return mView; }

private:
    TextureDesc mDesc;
    VkImage mImage = VK_NULL_HANDLE;
    VkImageView mView = VK_NULL_HANDLE;
    VkDeviceMemory mMemory = VK_NULL_HANDLE;
};

enum class Filter { Nearest, Linear };
enum class AddressMode { Clamp, Repeat };

struct SamplerDesc {
    Filter filter = Filter::Linear;
    AddressMode addressU = AddressMode::Clamp, addressV = AddressMode::Clamp, addressW = AddressMode::Clamp;
    std::string name;
};

class Sampler {
public:
    Sampler(std::shared_ptr<Device> device, const SamplerDesc& desc);
    ~Sampler();
    Sampler(const Sampler&) = delete;
    Sampler& operator=(const Sampler&) = delete;
    VkSampler vkSampler() const { return mSampler; }

private:
    std::shared_ptr<Device> mDevice;
    VkSampler mSampler = VK_NULL_HANDLE;
};

}  // namespace ghost::gpu
