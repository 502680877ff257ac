#include "Formats.h"

#include "Vk.h"

namespace ghost::gpu {

namespace {
struct FormatInfo {
    Format format;
    VkFormat vk;
    uint32_t bytes, channels;
    bool isFloat;
    const char* name;
};
constexpr FormatInfo kFormats[] = {
    {Format::R32Float, VK_FORMAT_R32_SFLOAT, 4, 1, true, "r32f"},
    {Format::RG32Float, VK_FORMAT_R32G32_SFLOAT, 8, 2, true, "rg32f"},
    {Format::RGBA32Float, VK_FORMAT_R32G32B32A32_SFLOAT, 16, 4, true, "rgba32f"},
    {Format::R16Float, VK_FORMAT_R16_SFLOAT, 2, 1, true, "r16f"},
    {Format::RGBA16Float, VK_FORMAT_R16G16B16A16_SFLOAT, 8, 4, true, "rgba16f"},
    {Format::R8Unorm, VK_FORMAT_R8_UNORM, 1, 1, true, "r8"},
    {Format::RGBA8Unorm, VK_FORMAT_R8G8B8A8_UNORM, 4, 4, true, "rgba8"},
    {Format::R32Uint, VK_FORMAT_R32_UINT, 4, 1, false, "r32ui"},
    {Format::RG32Uint, VK_FORMAT_R32G32_UINT, 8, 2, false, "rg32ui"},
    {Format::RGBA32Uint, VK_FORMAT_R32G32B32A32_UINT, 16, 4, false, "rgba32ui"},
};
const FormatInfo& info(Format f) { return kFormats[static_cast<uint32_t>(f)]; }
}  // namespace

uint32_t formatBytes(Format f) { return info(f).bytes; }
uint32_t formatChannels(Format f) { return info(f).channels; }
bool formatIsFloat(Format f) { return info(f).isFloat; }
const char* formatName(Format f) { return info(f).name; }
VkFormat toVkFormat(Format f) { return info(f).vk; }

bool parseFormat(const std::string& name, Format& out) {
    for (const auto& fi : kFormats)
        if (name == fi.name) {
            out = fi.format;
            return true;
        }
    return false;
}

const char* vkResultName(VkResult r) {
    switch (r) {
#define CASE(x) \
    case x:     \
        return #x;
        CASE(VK_SUCCESS)
        CASE(VK_NOT_READY)
        CASE(VK_TIMEOUT)
        CASE(VK_INCOMPLETE)
        CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
        CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        CASE(VK_ERROR_INITIALIZATION_FAILED)
        CASE(VK_ERROR_DEVICE_LOST)
        CASE(VK_ERROR_MEMORY_MAP_FAILED)
        CASE(VK_ERROR_LAYER_NOT_PRESENT)
        CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
        CASE(VK_ERROR_FEATURE_NOT_PRESENT)
        CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
        CASE(VK_ERROR_TOO_MANY_OBJECTS)
        CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
        CASE(VK_ERROR_OUT_OF_DATE_KHR)
        CASE(VK_SUBOPTIMAL_KHR)
        CASE(VK_ERROR_SURFACE_LOST_KHR)
#undef CASE
        default:
            return "VkResult(other)";
    }
}

}  // namespace ghost::gpu
