// Vk: private to framework/gpu. Pulls in Vulkan and the checking macro; no header outside gpu/ includes it.
#pragma once

#include <vulkan/vulkan.h>

#include "core/Error.h"
#include "gpu/Formats.h"

namespace ghost::gpu {

const char* vkResultName(VkResult r);
VkFormat toVkFormat(Format f);

}  // namespace ghost::gpu

#define VK_CHECK(expr)                                                                                  \
    do {                                                                                                \
        VkResult vkCheckResult_ = (expr);                                                               \
        if (vkCheckResult_ != VK_SUCCESS)                                                               \
            ::ghost::fail("Vulkan call failed: ", #expr, " returned ", ::ghost::gpu::vkResultName(vkCheckResult_)); \
    } while (0)
