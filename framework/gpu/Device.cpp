#include "gpu/Device.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "core/Hash.h"
#include "core/Log.h"
#include "gpu/Buffer.h"
#include "gpu/CommandList.h"
#include "gpu/PipelineCache.h"
#include "gpu/ShaderCompiler.h"
#include "gpu/Texture.h"
#include "gpu/Vk.h"

namespace ghost::gpu {

namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

DeviceType toDeviceType(VkPhysicalDeviceType t) {
    switch (t) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return DeviceType::Discrete;
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return DeviceType::Integrated;
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return DeviceType::Virtual;
        case VK_PHYSICAL_DEVICE_TYPE_CPU: return DeviceType::Cpu;
        default: return DeviceType::Other;
    }
}

// Lower is better: discrete GPUs first, CPU implementations last.
int typeRank(DeviceType t) {
    switch (t) {
        case DeviceType::Discrete: return 0;
        case DeviceType::Integrated: return 1;
        case DeviceType::Virtual: return 2;
        case DeviceType::Other: return 3;
        case DeviceType::Cpu: return 4;
    }
    return 5;
}

bool hasLayer(const char* name) {
    uint32_t n = 0;
    vkEnumerateInstanceLayerProperties(&n, nullptr);
    std::vector<VkLayerProperties> layers(n);
    vkEnumerateInstanceLayerProperties(&n, layers.data());
    for (auto& l : layers)
        if (std::strcmp(l.layerName, name) == 0) return true;
    return false;
}

bool hasDeviceExtension(VkPhysicalDevice pd, const char* name) {
    uint32_t n = 0;
    vkEnumerateDeviceExtensionProperties(pd, nullptr, &n, nullptr);
    std::vector<VkExtensionProperties> exts(n);
    vkEnumerateDeviceExtensionProperties(pd, nullptr, &n, exts.data());
    for (auto& e : exts)
        if (std::strcmp(e.extensionName, name) == 0) return true;
    return false;
}

VkInstance createInstance(bool validation, bool syncValidation, const std::vector<std::string>& extraExtensions) {
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "ghost-restir";
    app.pEngineName = "ghost-restir";
    app.apiVersion = VK_API_VERSION_1_3;
    std::vector<const char*> exts;
    for (auto& e : extraExtensions) exts.push_back(e.c_str());
    std::vector<const char*> layers;
    if (validation) {
        layers.push_back(kValidationLayer);
        exts.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    }
    VkInstanceCreateInfo ci{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    ci.pApplicationInfo = &app;
    ci.enabledExtensionCount = uint32_t(exts.size());
    ci.ppEnabledExtensionNames = exts.data();
    ci.enabledLayerCount = uint32_t(layers.size());
    ci.ppEnabledLayerNames = layers.data();
    // Synchronization validation reports missing or wrong barriers, which is what the barrier tracker must get right.
    VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
    VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
    features.enabledValidationFeatureCount = 1;
    features.pEnabledValidationFeatures = enables;
    if (validation && syncValidation) ci.pNext = &features;
    VkInstance instance = VK_NULL_HANDLE;
    VkResult r = vkCreateInstance(&ci, nullptr, &instance);
    if (r != VK_SUCCESS)
        fail("cannot create a Vulkan 1.3 instance (", vkResultName(r),
             "): is a Vulkan driver installed? (on Debian: mesa-vulkan-drivers for lavapipe)");
    return instance;
}

std::vector<VkPhysicalDevice> physicalDevices(VkInstance instance) {
    uint32_t n = 0;
    vkEnumeratePhysicalDevices(instance, &n, nullptr);
    std::vector<VkPhysicalDevice> devices(n);
    vkEnumeratePhysicalDevices(instance, &n, devices.data());
    return devices;
}

std::string describe(VkPhysicalDevice pd) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(pd, &p);
    return std::string(p.deviceName) + " [" + deviceTypeName(toDeviceType(p.deviceType)) + "]";
}

}  // namespace

const char* deviceTypeName(DeviceType t) {
    switch (t) {
        case DeviceType::Discrete: return "discrete";
        case DeviceType::Integrated: return "integrated";
        case DeviceType::Virtual: return "virtual";
        case DeviceType::Cpu: return "cpu";
        case DeviceType::Other: return "other";
    }
    return "?";
}

std::string DeviceInfo::summary() const {
    return name + " [" + deviceTypeName(type) + "], driver " + driverName + " " + driverInfo + ", Vulkan " + apiVersion;
}

std::vector<std::string> Device::listDevices() {
    VkInstance instance = createInstance(false, false, {});
    std::vector<std::string> out;
    for (auto pd : physicalDevices(instance)) out.push_back(describe(pd));
    vkDestroyInstance(instance, nullptr);
    return out;
}

std::shared_ptr<Device> Device::create(const DeviceDesc& desc) {
    std::shared_ptr<Device> device(new Device());
    device->init(desc);
    return device;
}

void Device::init(const DeviceDesc& descIn) {
    DeviceDesc desc = descIn;
    if (desc.nameFilter.empty())
        if (const char* env = std::getenv("GHOST_DEVICE")) desc.nameFilter = env;
    if (desc.validation && !hasLayer(kValidationLayer))
        fail("validation requested but ", kValidationLayer,
             " is not installed (on Debian: apt-get install vulkan-validationlayers)");
    mValidation = desc.validation;
    mInstance = createInstance(desc.validation, desc.syncValidation, desc.instanceExtensions);

    if (mValidation) {
        auto createMessenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(mInstance, "vkCreateDebugUtilsMessengerEXT"));
        VkDebugUtilsMessengerCreateInfoEXT mi{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
        mi.messageSeverity =
            VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
        mi.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                         VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
        mi.pfnUserCallback = &Device::debugCallback;
        mi.pUserData = this;
        VK_CHECK(createMessenger(mInstance, &mi, nullptr, &mMessenger));
        mSetObjectName = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
            vkGetInstanceProcAddr(mInstance, "vkSetDebugUtilsObjectNameEXT"));
        cmdBeginLabel = reinterpret_cast<PFN_vkCmdBeginDebugUtilsLabelEXT>(
            vkGetInstanceProcAddr(mInstance, "vkCmdBeginDebugUtilsLabelEXT"));
        cmdEndLabel = reinterpret_cast<PFN_vkCmdEndDebugUtilsLabelEXT>(
            vkGetInstanceProcAddr(mInstance, "vkCmdEndDebugUtilsLabelEXT"));
    }

    // Choose the physical device: by name when asked, else by type rank (stable among equals).
    auto devices = physicalDevices(mInstance);
    if (devices.empty()) fail("no Vulkan device found (on Debian: apt-get install mesa-vulkan-drivers for lavapipe)");
    std::vector<VkPhysicalDevice> candidates;
    for (auto pd : devices) {
        VkPhysicalDeviceProperties p;
        vkGetPhysicalDeviceProperties(pd, &p);
        if (p.apiVersion < VK_API_VERSION_1_3) continue;
        if (!desc.nameFilter.empty() && lower(p.deviceName).find(lower(desc.nameFilter)) == std::string::npos) continue;
        candidates.push_back(pd);
    }
    if (candidates.empty()) {
        std::string list;
        for (auto pd : devices) list += "\n  " + describe(pd);
        if (desc.nameFilter.empty()) fail("no Vulkan 1.3 device found; devices present:", list);
        fail("no Vulkan 1.3 device matches '", desc.nameFilter, "' (from --device or GHOST_DEVICE); devices present:",
             list);
    }
    std::stable_sort(candidates.begin(), candidates.end(), [](VkPhysicalDevice a, VkPhysicalDevice b) {
        VkPhysicalDeviceProperties pa, pb;
        vkGetPhysicalDeviceProperties(a, &pa);
        vkGetPhysicalDeviceProperties(b, &pb);
        return typeRank(toDeviceType(pa.deviceType)) < typeRank(toDeviceType(pb.deviceType));
    });
    mPhysicalDevice = candidates.front();

    // Device info.
    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceProperties2 props2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    props2.pNext = &driver;
    vkGetPhysicalDeviceProperties2(mPhysicalDevice, &props2);
    const auto& p = props2.properties;
    mInfo.name = p.deviceName;
    mInfo.driverName = driver.driverName;
    mInfo.loopLimiter = mInfo.driverName.find("llvmpipe") != std::string::npos;
    mInfo.driverInfo = driver.driverInfo;
    mInfo.apiVersion = std::to_string(VK_API_VERSION_MAJOR(p.apiVersion)) + "." +
                       std::to_string(VK_API_VERSION_MINOR(p.apiVersion)) + "." +
                       std::to_string(VK_API_VERSION_PATCH(p.apiVersion));
    mInfo.type = toDeviceType(p.deviceType);
    mInfo.timestampPeriodNs = p.limits.timestampPeriod;
    mInfo.maxStorageBufferRange = p.limits.maxStorageBufferRange;
    mInfo.maxComputeWorkGroupInvocations = p.limits.maxComputeWorkGroupInvocations;
    mInfo.minUniformBufferOffsetAlignment = p.limits.minUniformBufferOffsetAlignment;
    vkGetPhysicalDeviceMemoryProperties(mPhysicalDevice, &mMemoryProps);

    // One queue: the first family with compute (and graphics, which presentation and ImGui want).
    uint32_t nq = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(mPhysicalDevice, &nq, nullptr);
    std::vector<VkQueueFamilyProperties> families(nq);
    vkGetPhysicalDeviceQueueFamilyProperties(mPhysicalDevice, &nq, families.data());
    int chosen = -1;
    for (uint32_t i = 0; i < nq && chosen < 0; ++i)
        if ((families[i].queueFlags & VK_QUEUE_COMPUTE_BIT) && (families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT))
            chosen = int(i);
    for (uint32_t i = 0; i < nq && chosen < 0; ++i)
        if (families[i].queueFlags & VK_QUEUE_COMPUTE_BIT) chosen = int(i);
    if (chosen < 0) fail("device '", mInfo.name, "' has no compute queue");
    mQueueFamily = uint32_t(chosen);
    mInfo.timestampsSupported = families[mQueueFamily].timestampValidBits > 0;

    // Features: synchronization2 is required; the rest is enabled where supported.
    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceVulkan12Features f12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
    f12.pNext = &f13;
    VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    f2.pNext = &f12;
    vkGetPhysicalDeviceFeatures2(mPhysicalDevice, &f2);
    if (!f13.synchronization2) fail("device '", mInfo.name, "' lacks synchronization2");
    VkPhysicalDeviceVulkan13Features e13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    e13.synchronization2 = VK_TRUE;
    e13.maintenance4 = f13.maintenance4;
    VkPhysicalDeviceVulkan12Features e12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
    e12.pNext = &e13;
    e12.scalarBlockLayout = f12.scalarBlockLayout;
    e12.shaderFloat16 = f12.shaderFloat16;
    e12.storageBuffer8BitAccess = f12.storageBuffer8BitAccess;
    e12.shaderInt8 = f12.shaderInt8;
    e12.hostQueryReset = f12.hostQueryReset;
    e12.timelineSemaphore = f12.timelineSemaphore;
    VkPhysicalDeviceFeatures2 e2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    e2.pNext = &e12;
    e2.features.shaderInt64 = f2.features.shaderInt64;
    e2.features.shaderStorageImageReadWithoutFormat = f2.features.shaderStorageImageReadWithoutFormat;
    e2.features.shaderStorageImageWriteWithoutFormat = f2.features.shaderStorageImageWriteWithoutFormat;
    e2.features.fragmentStoresAndAtomics = f2.features.fragmentStoresAndAtomics;
    e2.features.shaderImageGatherExtended = f2.features.shaderImageGatherExtended;
    // Indexing an array of storage buffers with a dynamically uniform index (the scene's grid slots): without it
    // the shaders pick the buffer with a switch, which costs lavapipe about 3x in the volume lookups
    // (ghost-bench-pathtracer --levers).
    e2.features.shaderStorageBufferArrayDynamicIndexing = f2.features.shaderStorageBufferArrayDynamicIndexing;
    mInfo.dynamicBufferIndexing = f2.features.shaderStorageBufferArrayDynamicIndexing == VK_TRUE;

    std::vector<const char*> deviceExts;
    if (desc.presentation) {
        if (!hasDeviceExtension(mPhysicalDevice, VK_KHR_SWAPCHAIN_EXTENSION_NAME))
            fail("device '", mInfo.name, "' cannot present (no VK_KHR_swapchain)");
        deviceExts.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
    }
    float priority = 1.f;
    VkDeviceQueueCreateInfo qi{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    qi.queueFamilyIndex = mQueueFamily;
    qi.queueCount = 1;
    qi.pQueuePriorities = &priority;
    VkDeviceCreateInfo di{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    di.pNext = &e2;
    di.queueCreateInfoCount = 1;
    di.pQueueCreateInfos = &qi;
    di.enabledExtensionCount = uint32_t(deviceExts.size());
    di.ppEnabledExtensionNames = deviceExts.data();
    VK_CHECK(vkCreateDevice(mPhysicalDevice, &di, nullptr, &mDevice));
    vkGetDeviceQueue(mDevice, mQueueFamily, 0, &mQueue);

    mShaderCompiler = std::make_unique<ShaderCompiler>(shaderCacheDir());
    if (mInfo.dynamicBufferIndexing && !std::getenv("GHOST_NO_DYNAMIC_INDEXING"))
        mShaderCompiler->setDeviceDefines({{"GHOST_DYNAMIC_BUFFER_INDEXING", ""}});
    PipelineCacheIdentity identity;
    identity.vendorId = p.vendorID;
    identity.deviceId = p.deviceID;
    identity.driverVersion = p.driverVersion;
    std::copy(std::begin(p.pipelineCacheUUID), std::end(p.pipelineCacheUUID), identity.uuid.begin());
    identity.driverInfoHash = Hasher().add(mInfo.driverName).add(mInfo.driverInfo).value();
    const std::string cacheDir = shaderCacheDir();
    mPipelineCache = std::make_unique<PipelineCache>(
        mDevice, identity, cacheDir.empty() ? std::filesystem::path() : std::filesystem::path(cacheDir) / "pipelines");
    if (!desc.quiet)
        log::info("device: ", mInfo.summary(), mValidation ? " (validation on)" : "");
}

Device::~Device() {
    if (mDevice) vkDeviceWaitIdle(mDevice);
    if (mPipelineCache) mPipelineCache->save();
    mPipelineCache.reset();
    mShaderCompiler.reset();
    if (mDevice) vkDestroyDevice(mDevice, nullptr);
    if (mMessenger) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(mInstance, "vkDestroyDebugUtilsMessengerEXT"));
        destroy(mInstance, mMessenger, nullptr);
    }
    if (mInstance) vkDestroyInstance(mInstance, nullptr);
}

VKAPI_ATTR VkBool32 VKAPI_CALL Device::debugCallback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                     VkDebugUtilsMessageTypeFlagsEXT,
                                                     const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    auto* self = static_cast<Device*>(user);
    std::string msg = data && data->pMessage ? data->pMessage : "(no message)";
    const bool isError = severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    log::write(isError ? log::Level::Error : log::Level::Warning, "[vulkan validation] " + msg);
    self->mValidationCount++;
    std::lock_guard lock(self->mValidationMutex);
    self->mValidationRecent.push_back(msg);
    if (self->mValidationRecent.size() > 16) self->mValidationRecent.erase(self->mValidationRecent.begin());
    return VK_FALSE;
}

ValidationStats Device::validationStats() const {
    std::lock_guard lock(mValidationMutex);
    return {mValidationCount.load(), mValidationRecent};
}

uint32_t Device::findMemoryType(uint32_t typeBits, VkMemoryPropertyFlags props) const {
    for (uint32_t i = 0; i < mMemoryProps.memoryTypeCount; ++i)
        if ((typeBits & (1u << i)) && (mMemoryProps.memoryTypes[i].propertyFlags & props) == props) return i;
    return UINT32_MAX;
}

void Device::setObjectName(uint64_t handle, VkObjectType type, const std::string& name) const {
    if (!mSetObjectName || name.empty()) return;
    VkDebugUtilsObjectNameInfoEXT ni{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
    ni.objectType = type;
    ni.objectHandle = handle;
    ni.pObjectName = name.c_str();
    mSetObjectName(mDevice, &ni);
}

BufferPtr Device::createBuffer(const BufferDesc& desc) { return std::make_shared<Buffer>(shared_from_this(), desc); }
TexturePtr Device::createTexture(const TextureDesc& desc) {
    return std::make_shared<Texture>(shared_from_this(), desc);
}
SamplerPtr Device::createSampler(const SamplerDesc& desc) {
    return std::make_shared<Sampler>(shared_from_this(), desc);
}
std::unique_ptr<CommandList> Device::createCommandList(const std::string& name) {
    return std::make_unique<CommandList>(shared_from_this(), name);
}
ShaderCompiler& Device::shaderCompiler() { return *mShaderCompiler; }
PipelineCache& Device::pipelineCache() { return *mPipelineCache; }

std::string Device::shaderCacheDir() {
    if (const char* env = std::getenv("GHOST_SHADER_CACHE")) return env;
    return GHOST_SHADER_CACHE_DIR;
}

void Device::submit(CommandList& cmd) {
    std::lock_guard lock(mQueueMutex);
    cmd.submitTo(mQueue);
}

void Device::submit(CommandList& cmd, VkSemaphore wait, VkPipelineStageFlags2 waitStage, VkSemaphore signal) {
    VkSemaphoreSubmitInfo waitInfo{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    waitInfo.semaphore = wait;
    waitInfo.stageMask = waitStage;
    VkSemaphoreSubmitInfo signalInfo{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    signalInfo.semaphore = signal;
    signalInfo.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    std::lock_guard lock(mQueueMutex);
    cmd.submitTo(mQueue, wait ? &waitInfo : nullptr, signal ? &signalInfo : nullptr);
}

VkResult Device::present(const VkPresentInfoKHR& info) {
    std::lock_guard lock(mQueueMutex);
    return vkQueuePresentKHR(mQueue, &info);
}

void Device::submitAndWait(CommandList& cmd) {
    submit(cmd);
    cmd.wait();
}

void Device::waitIdle() { vkDeviceWaitIdle(mDevice); }

void Device::upload(Buffer& dst, const void* data, uint64_t size, uint64_t dstOffset) {
    auto cmd = createCommandList("upload");
    cmd->uploadBuffer(dst, data, size, dstOffset);
    submitAndWait(*cmd);
}

void Device::upload(Texture& dst, const void* data, uint64_t size) {
    auto cmd = createCommandList("upload");
    cmd->uploadTexture(dst, data, size);
    submitAndWait(*cmd);
}

std::vector<uint8_t> Device::readback(Buffer& src) {
    auto staging = createBuffer({src.size(), MemoryType::Readback, "readback"});
    auto cmd = createCommandList("readback");
    cmd->copyBuffer(src, *staging, src.size());
    cmd->hostReadBarrier(*staging);
    submitAndWait(*cmd);
    std::vector<uint8_t> out(src.size());
    std::memcpy(out.data(), staging->mapped(), out.size());
    return out;
}

std::vector<uint8_t> Device::readback(Texture& src) {
    auto staging = createBuffer({src.sizeBytes(), MemoryType::Readback, "readback"});
    auto cmd = createCommandList("readback");
    cmd->copyTextureToBuffer(src, *staging);
    cmd->hostReadBarrier(*staging);
    submitAndWait(*cmd);
    std::vector<uint8_t> out(src.sizeBytes());
    std::memcpy(out.data(), staging->mapped(), out.size());
    return out;
}

}  // namespace ghost::gpu
