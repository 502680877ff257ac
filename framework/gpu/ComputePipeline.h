// ComputePipeline: a compiled compute program, its reflection, and the Vulkan pipeline and layouts built from
// that reflection. Host code never counts bindings: ShaderVars binds by name.
#pragma once

#include <vulkan/vulkan.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "gpu/Reflection.h"
#include "gpu/ShaderCompiler.h"

namespace ghost::gpu {

class Device;

class ComputePipeline {
public:
    // Compiles (or takes from the cache) and creates the pipeline. Throws ShaderCompileError on bad source.
    static std::shared_ptr<ComputePipeline> create(std::shared_ptr<Device> device, const ShaderSource& source,
                                                   const std::string& name = "");
    ~ComputePipeline();
    ComputePipeline(const ComputePipeline&) = delete;
    ComputePipeline& operator=(const ComputePipeline&) = delete;

    const std::string& name() const { return mName; }
    const ProgramReflection& reflection() const { return mReflection; }
    std::array<uint32_t, 3> localSize() const { return mReflection.localSize; }
    const CompiledShader& shader() const { return mShader; }
    const ShaderSource& source() const { return mSource; }
    double pipelineCreateMs() const { return mCreateMs; }

    VkPipeline vkPipeline() const { return mPipeline; }
    VkPipelineLayout vkLayout() const { return mLayout; }
    const std::vector<VkDescriptorSetLayout>& vkSetLayouts() const { return mSetLayouts; }

private:
    ComputePipeline() = default;
    std::shared_ptr<Device> mDevice;
    std::string mName;
    ShaderSource mSource;
    CompiledShader mShader;
    ProgramReflection mReflection;
    double mCreateMs = 0.0;
    VkShaderModule mModule = VK_NULL_HANDLE;
    VkPipeline mPipeline = VK_NULL_HANDLE;
    VkPipelineLayout mLayout = VK_NULL_HANDLE;
    std::vector<VkDescriptorSetLayout> mSetLayouts;  // index = set number (empty sets get empty layouts)
};

using ComputePipelinePtr = std::shared_ptr<ComputePipeline>;

VkDescriptorType toVkDescriptorType(BindingKind kind);

}  // namespace ghost::gpu
