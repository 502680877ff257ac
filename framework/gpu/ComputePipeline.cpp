#include "gpu/ComputePipeline.h"

#include <chrono>

#include "core/Hash.h"
#include "core/Log.h"
#include "gpu/Device.h"
#include "gpu/PipelineBatch.h"
#include "gpu/PipelineCache.h"
#include "gpu/Vk.h"

namespace ghost::gpu {

VkDescriptorType toVkDescriptorType(BindingKind kind) {
    switch (kind) {
        case BindingKind::StorageBuffer: return VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        case BindingKind::UniformBuffer: return VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
        case BindingKind::StorageImage: return VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
        case BindingKind::SampledImage: return VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE;
        case BindingKind::CombinedImageSampler: return VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        case BindingKind::Sampler: return VK_DESCRIPTOR_TYPE_SAMPLER;
    }
    return VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
}

std::shared_ptr<ComputePipeline> ComputePipeline::create(std::shared_ptr<Device> device, const ShaderSource& source,
                                                         const std::string& name) {
    std::shared_ptr<ComputePipeline> p(new ComputePipeline());
    p->mDevice = device;
    p->mSource = source;
    p->mName = name.empty() ? source.file.filename().string() : name;
    p->mShader = device->shaderCompiler().compile(source);
    p->mReflection = reflectSpirv(p->mShader.spirvReflect);
    const auto& refl = p->mReflection;
    VkDevice dev = device->vkDevice();

    // Two variables on one (set, binding) would make binding by name ambiguous.
    for (size_t i = 0; i < refl.bindings.size(); ++i)
        for (size_t j = i + 1; j < refl.bindings.size(); ++j)
            if (refl.bindings[i].set == refl.bindings[j].set && refl.bindings[i].binding == refl.bindings[j].binding)
                fail("shader '", source.file.string(), "': variables '", refl.bindings[i].name, "' and '",
                     refl.bindings[j].name, "' share set ", refl.bindings[i].set, " binding ", refl.bindings[i].binding);

    uint32_t setCount = 0;
    for (const auto& b : refl.bindings) setCount = std::max(setCount, b.set + 1);
    p->mSetLayouts.resize(setCount, VK_NULL_HANDLE);
    for (uint32_t s = 0; s < setCount; ++s) {
        std::vector<VkDescriptorSetLayoutBinding> lb;
        for (const auto& b : refl.bindings)
            if (b.set == s) lb.push_back({b.binding, toVkDescriptorType(b.kind), b.count, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
        VkDescriptorSetLayoutCreateInfo li{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
        li.bindingCount = uint32_t(lb.size());
        li.pBindings = lb.data();
        VK_CHECK(vkCreateDescriptorSetLayout(dev, &li, nullptr, &p->mSetLayouts[s]));
    }
    VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, refl.pushConstants ? refl.pushConstants->size : 0};
    VkPipelineLayoutCreateInfo pl{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    pl.setLayoutCount = setCount;
    pl.pSetLayouts = p->mSetLayouts.data();
    pl.pushConstantRangeCount = refl.pushConstants ? 1 : 0;
    pl.pPushConstantRanges = &range;
    VK_CHECK(vkCreatePipelineLayout(dev, &pl, nullptr, &p->mLayout));

    VkShaderModuleCreateInfo mi{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    mi.codeSize = p->mShader.spirv.size() * 4;
    mi.pCode = p->mShader.spirv.data();
    VK_CHECK(vkCreateShaderModule(dev, &mi, nullptr, &p->mModule));

    Hasher key;
    key.add(p->mShader.spirv.data(), p->mShader.spirv.size() * 4).add(uint64_t(range.size));
    for (const auto& b : refl.bindings) key.add(uint64_t(b.set) << 32 | b.binding).add(uint64_t(b.kind)).add(b.count);
    p->mKey = key.value();

    if (PipelineBatch* batch = PipelineBatch::current(*device)) {
        batch->defer(p);
    } else {
        const bool isNew = !device->pipelineCache().knows(p->mKey);
        if (isNew) log::info("compiling 1 kernel (", p->mName, "; first run on this device, cached afterwards)...");
        p->build();
        if (isNew) device->pipelineCache().save();
    }
    return p;
}

void ComputePipeline::build() const {
    std::call_once(mBuilt, [this] {
        VkComputePipelineCreateInfo ci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
        ci.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
        ci.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
        ci.stage.module = mModule;
        ci.stage.pName = "main";
        ci.layout = mLayout;
        auto t0 = std::chrono::steady_clock::now();
        VkResult r = vkCreateComputePipelines(mDevice->vkDevice(), mDevice->pipelineCache().handle(), 1, &ci, nullptr,
                                              &mPipeline);
        if (r != VK_SUCCESS)
            fail("kernel '", mName, "': vkCreateComputePipelines returned ", vkResultName(r));
        mCreateMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        mDevice->pipelineCache().remember(mKey);
        mDevice->setObjectName(uint64_t(mPipeline), VK_OBJECT_TYPE_PIPELINE, mName);
    });
}

ComputePipeline::~ComputePipeline() {
    VkDevice dev = mDevice->vkDevice();
    vkDestroyPipeline(dev, mPipeline, nullptr);
    vkDestroyShaderModule(dev, mModule, nullptr);
    vkDestroyPipelineLayout(dev, mLayout, nullptr);
    for (auto l : mSetLayouts) vkDestroyDescriptorSetLayout(dev, l, nullptr);
}

}  // namespace ghost::gpu
