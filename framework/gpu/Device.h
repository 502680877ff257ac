// Device: the Vulkan instance, the chosen physical device, its compute queue, and the factory for every GPU
// resource. Device choice prefers a discrete GPU, then integrated, virtual, and last a CPU implementation
// (Mesa lavapipe); `DeviceDesc::nameFilter` (the --device option or the GHOST_DEVICE environment variable)
// picks the first device whose name contains it. Validation layers are enabled on request; every validation
// warning or error is logged and counted, so tests can require zero.
#pragma once

#include <vulkan/vulkan.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "gpu/Formats.h"

namespace ghost::gpu {

class Buffer;
class Texture;
class Sampler;
class CommandList;
class ShaderCompiler;
class PipelineCache;
struct BufferDesc;
struct TextureDesc;
struct SamplerDesc;
using BufferPtr = std::shared_ptr<Buffer>;
using TexturePtr = std::shared_ptr<Texture>;
using SamplerPtr = std::shared_ptr<Sampler>;

enum class DeviceType { Discrete, Integrated, Virtual, Cpu, Other };
const char* deviceTypeName(DeviceType t);

struct DeviceDesc {
    std::string nameFilter;                       // substring of the device name, case-insensitive; "" = best
    bool validation = false;                      // VK_LAYER_KHRONOS_validation + debug messenger
    bool syncValidation = true;                   // with validation: also the layer's synchronization checks
    std::vector<std::string> instanceExtensions;  // e.g. the ones GLFW asks for, for presentation
    bool presentation = false;                    // enable VK_KHR_swapchain on the device
    bool quiet = false;                           // do not print the chosen device
};

struct DeviceInfo {
    std::string name;
    std::string driverName;
    std::string driverInfo;
    std::string apiVersion;
    DeviceType type = DeviceType::Other;
    double timestampPeriodNs = 1.0;
    bool timestampsSupported = false;  // timestamp queries on the chosen queue
    bool dynamicBufferIndexing = false;  // shaderStorageBufferArrayDynamicIndexing (enabled when present)
    // The driver silently ends a top-level shader loop after about 65535 iterations of everything nested in it
    // (lavapipe's gallivm: shaders/limits.glsl, measured by tests/gpu/LoopLimitTest.cpp).
    bool loopLimiter = false;
    uint64_t maxStorageBufferRange = 0;
    uint64_t maxComputeWorkGroupInvocations = 0;
    uint64_t minUniformBufferOffsetAlignment = 256;
    std::string summary() const;  // "llvmpipe (LLVM 15.0.6, 256 bits) [cpu] driver llvmpipe Mesa 22.3.6"
};

// Counts and keeps validation-layer messages (warnings and errors).
struct ValidationStats {
    uint64_t messages = 0;
    std::vector<std::string> recent;  // the last few, for test failure output
};

class Device : public std::enable_shared_from_this<Device> {
public:
    // Throws ghost::Error naming the available devices when nameFilter matches none.
    static std::shared_ptr<Device> create(const DeviceDesc& desc = {});
    // Names and types of every Vulkan device present, for --list-devices and error messages.
    static std::vector<std::string> listDevices();
    ~Device();
    Device(const Device&) = delete;
    Device& operator=(const Device&) = delete;

    const DeviceInfo& info() const { return mInfo; }
    bool validationEnabled() const { return mValidation; }
    ValidationStats validationStats() const;
    uint64_t validationMessageCount() const { return mValidationCount.load(); }

    BufferPtr createBuffer(const BufferDesc& desc);
    TexturePtr createTexture(const TextureDesc& desc);
    SamplerPtr createSampler(const SamplerDesc& desc);
    std::unique_ptr<CommandList> createCommandList(const std::string& name = "");
    ShaderCompiler& shaderCompiler();
    // The VkPipelineCache every pipeline is built through, persisted under <shader cache>/pipelines/ (saved when
    // new pipelines were built and when the device is destroyed).
    PipelineCache& pipelineCache();
    // The on-disk shader cache folder: $GHOST_SHADER_CACHE when set (an empty value disables the caches), else
    // the build's shader-cache/.
    static std::string shaderCacheDir();

    // Submits recorded commands; the list's fence signals on completion (CommandList::wait).
    void submit(CommandList& cmd);
    void submitAndWait(CommandList& cmd);
    // framework/gpu internals (Presenter): a submission that waits on one binary semaphore at `waitStage` and
    // signals another (either may be VK_NULL_HANDLE), and vkQueuePresentKHR, both under the queue lock.
    void submit(CommandList& cmd, VkSemaphore wait, VkPipelineStageFlags2 waitStage, VkSemaphore signal);
    VkResult present(const VkPresentInfoKHR& info);
    void waitIdle();

    // Synchronous conveniences (tests, loaders): staging copies through a temporary command list.
    void upload(Buffer& dst, const void* data, uint64_t size, uint64_t dstOffset = 0);
    void upload(Texture& dst, const void* data, uint64_t size);
    std::vector<uint8_t> readback(Buffer& src);
    std::vector<uint8_t> readback(Texture& src);  // tightly packed texels, row 0 first

    // Private to framework/gpu (used by resources and command lists).
    VkDevice vkDevice() const { return mDevice; }
    VkPhysicalDevice vkPhysicalDevice() const { return mPhysicalDevice; }
    VkInstance vkInstance() const { return mInstance; }
    VkQueue vkQueue() const { return mQueue; }
    uint32_t queueFamily() const { return mQueueFamily; }
    uint32_t findMemoryType(uint32_t typeBits, VkMemoryPropertyFlags props) const;
    void setObjectName(uint64_t handle, VkObjectType type, const std::string& name) const;
    PFN_vkCmdBeginDebugUtilsLabelEXT cmdBeginLabel = nullptr;
    PFN_vkCmdEndDebugUtilsLabelEXT cmdEndLabel = nullptr;

private:
    Device() = default;
    void init(const DeviceDesc& desc);
    static VKAPI_ATTR VkBool32 VKAPI_CALL debugCallback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                        VkDebugUtilsMessageTypeFlagsEXT types,
                                                        const VkDebugUtilsMessengerCallbackDataEXT* data, void* user);

    VkInstance mInstance = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT mMessenger = VK_NULL_HANDLE;
    VkPhysicalDevice mPhysicalDevice = VK_NULL_HANDLE;
    VkDevice mDevice = VK_NULL_HANDLE;
    VkQueue mQueue = VK_NULL_HANDLE;
    uint32_t mQueueFamily = 0;
    VkPhysicalDeviceMemoryProperties mMemoryProps{};
    PFN_vkSetDebugUtilsObjectNameEXT mSetObjectName = nullptr;
    bool mValidation = false;
    DeviceInfo mInfo;
    std::unique_ptr<ShaderCompiler> mShaderCompiler;
    std::unique_ptr<PipelineCache> mPipelineCache;
    std::mutex mQueueMutex;

    mutable std::mutex mValidationMutex;
    std::atomic<uint64_t> mValidationCount{0};
    std::vector<std::string> mValidationRecent;
};

using DevicePtr = std::shared_ptr<Device>;

}  // namespace ghost::gpu
