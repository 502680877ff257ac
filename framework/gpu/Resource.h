// Resource: what Buffer and Texture share: a name, the device that made them, and the access state that
// CommandList tracks to insert barriers. State is tracked in recording order on the host, so command lists
// that touch the same resources must be submitted in the order they were recorded.
#pragma once

#include <vulkan/vulkan.h>

#include <memory>
#include <string>

namespace ghost::gpu {

class Device;

// Last access of a resource, in synchronization2 terms.
struct AccessState {
    VkPipelineStageFlags2 writeStage = VK_PIPELINE_STAGE_2_NONE;  // stage of the last write (NONE: none pending)
    VkAccessFlags2 writeAccess = VK_ACCESS_2_NONE;
    VkPipelineStageFlags2 visibleStages = VK_PIPELINE_STAGE_2_NONE;  // stages the last write was made visible to
    VkAccessFlags2 visibleAccess = VK_ACCESS_2_NONE;
    VkPipelineStageFlags2 readStages = VK_PIPELINE_STAGE_2_NONE;     // reads since the last write (for WAR)
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
};

class Resource : public std::enable_shared_from_this<Resource> {
public:
    virtual ~Resource() = default;
    const std::string& name() const { return mName; }
    AccessState& state() { return mState; }

protected:
    Resource(std::shared_ptr<Device> device, std::string name) : mDevice(std::move(device)), mName(std::move(name)) {}
    std::shared_ptr<Device> mDevice;
    std::string mName;
    AccessState mState;
};

}  // namespace ghost::gpu
