// ComputePipeline: a compiled compute program, its reflection, and the Vulkan pipeline and layouts built from
// that reflection. Host code never counts bindings: ShaderVars binds by name.
//
// The driver's pipeline (vkCreateComputePipelines, through the device's PipelineCache) is built at create(),
// unless a PipelineBatch is open on the calling thread for the device: then it is built when the batch finishes,
// with the batch's other pipelines, in parallel (the render graph compiles each plan inside one batch), or at
// its first use, whichever comes first.
#pragma once

#include <vulkan/vulkan.h>

#include <array>
#include <map>
#include <memory>
#include <mutex>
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
    // Time vkCreateComputePipelines took (0 until the pipeline is built).
    double pipelineCreateMs() const { return mCreateMs; }
    // Identifies the pipeline's SPIR-V and layout: what the device's PipelineCache remembers.
    uint64_t cacheKey() const { return mKey; }
    // Builds the driver's pipeline now if it is still deferred (thread-safe; throws on a driver error).
    void build() const;

    VkPipeline vkPipeline() const {
        build();
        return mPipeline;
    }
    VkPipelineLayout vkLayout() const { return mLayout; }
    const std::vector<VkDescriptorSetLayout>& vkSetLayouts() const { return mSetLayouts; }

private:
    ComputePipeline() = default;
    std::shared_ptr<Device> mDevice;
    std::string mName;
    ShaderSource mSource;
    CompiledShader mShader;
    ProgramReflection mReflection;
    uint64_t mKey = 0;
    mutable double mCreateMs = 0.0;
    mutable std::once_flag mBuilt;
    VkShaderModule mModule = VK_NULL_HANDLE;
    mutable VkPipeline mPipeline = VK_NULL_HANDLE;
    VkPipelineLayout mLayout = VK_NULL_HANDLE;
    std::vector<VkDescriptorSetLayout> mSetLayouts;  // index = set number (empty sets get empty layouts)
};

using ComputePipelinePtr = std::shared_ptr<ComputePipeline>;

// Pipelines kept by name and defines, each built once by `build(defines)`: for a pass that builds a kernel per plan
// (for the scene's kind, a property, another pass's choice) in compile(), so that a recompile reuses a variant.
class PipelineVariants {
public:
    template <typename Build>
    ComputePipelinePtr get(const std::string& name, std::vector<ShaderDefine> defines, Build&& build) {
        std::string key = name;
        for (const auto& d : defines) key += " " + d.name + "=" + d.value;
        ComputePipelinePtr& p = mPipelines[key];
        if (!p) p = build(std::move(defines));
        return p;
    }

private:
    std::map<std::string, ComputePipelinePtr> mPipelines;
};

VkDescriptorType toVkDescriptorType(BindingKind kind);

}  // namespace ghost::gpu
