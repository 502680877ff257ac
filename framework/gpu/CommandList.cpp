#include "gpu/CommandList.h"

#include <algorithm>
#include <cstring>

#include "gpu/Buffer.h"
#include "gpu/ComputePipeline.h"
#include "gpu/Device.h"
#include "gpu/ShaderVars.h"
#include "gpu/Texture.h"
#include "gpu/Vk.h"

namespace ghost::gpu {

namespace {
constexpr uint64_t kUniformChunkSize = 256 * 1024;
constexpr VkPipelineStageFlags2 kCompute = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
constexpr VkPipelineStageFlags2 kTransfer = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;

uint64_t alignUp(uint64_t v, uint64_t a) { return (v + a - 1) / a * a; }
}  // namespace

CommandList::CommandList(std::shared_ptr<Device> device, std::string name) : mDevice(std::move(device)), mName(std::move(name)) {
    VkDevice dev = mDevice->vkDevice();
    VkCommandPoolCreateInfo pi{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pi.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pi.queueFamilyIndex = mDevice->queueFamily();
    VK_CHECK(vkCreateCommandPool(dev, &pi, nullptr, &mPool));
    VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    ai.commandPool = mPool;
    ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    ai.commandBufferCount = 1;
    VK_CHECK(vkAllocateCommandBuffers(dev, &ai, &mCmd));
    VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VK_CHECK(vkCreateFence(dev, &fi, nullptr, &mFence));
    mDevice->setObjectName(uint64_t(mCmd), VK_OBJECT_TYPE_COMMAND_BUFFER, mName);
    mTracker->device = dev;
    mTracker->fence = mFence;
    reset();
}

uint64_t SubmissionTracker::poll() {
    if (completed < submitted && fence && vkGetFenceStatus(device, fence) == VK_SUCCESS) completed = submitted;
    return completed;
}

void SubmissionTracker::wait(uint64_t n) {
    GHOST_ASSERT(n <= submitted, "waiting for a submission that was never made");
    if (completed >= n || !fence) return;
    VK_CHECK(vkWaitForFences(device, 1, &fence, VK_TRUE, UINT64_MAX));
    completed = submitted;
}

CommandList::~CommandList() {
    wait();
    mTracker->completed = mTracker->submitted;
    mTracker->fence = VK_NULL_HANDLE;
    VkDevice dev = mDevice->vkDevice();
    if (mRecording) vkEndCommandBuffer(mCmd);
    for (auto p : mDescriptorPools) vkDestroyDescriptorPool(dev, p, nullptr);
    vkDestroyFence(dev, mFence, nullptr);
    vkDestroyCommandPool(dev, mPool, nullptr);
}

void CommandList::reset() {
    wait();
    VkDevice dev = mDevice->vkDevice();
    if (mRecording) vkEndCommandBuffer(mCmd);
    VK_CHECK(vkResetCommandBuffer(mCmd, 0));
    for (auto p : mDescriptorPools) VK_CHECK(vkResetDescriptorPool(dev, p, 0));
    mActiveDescriptorPool = 0;
    for (auto& c : mUniformChunks) c.used = 0;
    mKeepAlive.clear();
    mBarrierCount = 0;
    mDispatchCount = 0;
    VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(mCmd, &bi));
    mRecording = true;
}

void CommandList::ensureRecording() {
    if (!mRecording) reset();
}

void CommandList::wait() {
    if (!mInFlight) return;
    VK_CHECK(vkWaitForFences(mDevice->vkDevice(), 1, &mFence, VK_TRUE, UINT64_MAX));
    mInFlight = false;
    mTracker->completed = mTracker->submitted;
}

bool CommandList::isComplete() const {
    return !mInFlight || vkGetFenceStatus(mDevice->vkDevice(), mFence) == VK_SUCCESS;
}

void CommandList::submitTo(VkQueue queue) { submitTo(queue, nullptr, nullptr); }

void CommandList::submitTo(VkQueue queue, const VkSemaphoreSubmitInfo* wait, const VkSemaphoreSubmitInfo* signal) {
    GHOST_ASSERT(mRecording, "command list '", mName, "' submitted twice without reset");
    flushBarriers();
    VK_CHECK(vkEndCommandBuffer(mCmd));
    mRecording = false;
    VK_CHECK(vkResetFences(mDevice->vkDevice(), 1, &mFence));
    VkCommandBufferSubmitInfo ci{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    ci.commandBuffer = mCmd;
    VkSubmitInfo2 si{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    si.commandBufferInfoCount = 1;
    si.pCommandBufferInfos = &ci;
    si.waitSemaphoreInfoCount = wait ? 1 : 0;
    si.pWaitSemaphoreInfos = wait;
    si.signalSemaphoreInfoCount = signal ? 1 : 0;
    si.pSignalSemaphoreInfos = signal;
    VK_CHECK(vkQueueSubmit2(queue, 1, &si, mFence));
    mInFlight = true;
    mTracker->submitted++;
}

// Barrier planning from the resource's last access (see AccessState). A layout change reads and writes the whole
// image, so it waits for every earlier access and is then treated as a write at the new stage.
bool CommandList::plan(Resource& r, VkPipelineStageFlags2 stage, VkAccessFlags2 access, bool write,
                       VkImageLayout layout, VkPipelineStageFlags2& srcStage, VkAccessFlags2& srcAccess,
                       VkImageLayout& oldLayout) {
    AccessState& s = r.state();
    srcStage = VK_PIPELINE_STAGE_2_NONE;
    srcAccess = VK_ACCESS_2_NONE;
    oldLayout = s.layout;
    if (layout != VK_IMAGE_LAYOUT_UNDEFINED && s.layout != layout) {
        srcStage = s.writeStage | s.readStages;
        srcAccess = s.writeAccess;
        s.layout = layout;
        s.writeStage = stage;
        s.writeAccess = write ? access : VK_ACCESS_2_NONE;
        s.visibleStages = write ? VK_PIPELINE_STAGE_2_NONE : stage;
        s.visibleAccess = write ? VK_ACCESS_2_NONE : access;
        s.readStages = write ? VK_PIPELINE_STAGE_2_NONE : stage;
        return true;
    }
    bool need = false;
    if (s.writeStage != VK_PIPELINE_STAGE_2_NONE) {
        const bool visible = !write && (s.visibleStages & stage) == stage && (s.visibleAccess & access) == access;
        if (!visible) {
            need = true;
            srcStage |= s.writeStage;
            srcAccess |= s.writeAccess;
        }
    }
    if (write && s.readStages != VK_PIPELINE_STAGE_2_NONE) {
        need = true;
        srcStage |= s.readStages;  // write-after-read: execution dependency only
    }
    if (write) {
        s.writeStage = stage;
        s.writeAccess = access;
        s.visibleStages = s.visibleAccess = 0;
        s.readStages = 0;
    } else {
        s.readStages |= stage;
        if (need) {
            s.visibleStages |= stage;
            s.visibleAccess |= access;
        }
    }
    return need;
}

void CommandList::track(Buffer& buffer, VkPipelineStageFlags2 stage, VkAccessFlags2 access, bool write) {
    VkPipelineStageFlags2 srcStage;
    VkAccessFlags2 srcAccess;
    VkImageLayout oldLayout;
    keepAlive(buffer.shared_from_this());
    if (!plan(buffer, stage, access, write, VK_IMAGE_LAYOUT_UNDEFINED, srcStage, srcAccess, oldLayout) ||
        !mAutomaticBarriers)
        return;
    VkBufferMemoryBarrier2 b{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
    b.srcStageMask = srcStage;
    b.srcAccessMask = srcAccess;
    b.dstStageMask = stage;
    b.dstAccessMask = access;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.buffer = buffer.vkBuffer();
    b.offset = 0;
    b.size = VK_WHOLE_SIZE;
    mPendingBuffer.push_back(b);
}

void CommandList::track(Texture& texture, VkPipelineStageFlags2 stage, VkAccessFlags2 access, bool write,
                        VkImageLayout layout) {
    VkPipelineStageFlags2 srcStage;
    VkAccessFlags2 srcAccess;
    VkImageLayout oldLayout;
    keepAlive(texture.shared_from_this());
    if (!plan(texture, stage, access, write, layout, srcStage, srcAccess, oldLayout)) return;
    if (!mAutomaticBarriers && oldLayout == layout) return;  // layout changes stay
    VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    b.srcStageMask = srcStage;
    b.srcAccessMask = srcAccess;
    b.dstStageMask = stage;
    b.dstAccessMask = access;
    b.oldLayout = oldLayout;  // UNDEFINED on first use: contents are discarded
    b.newLayout = layout;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = texture.vkImage();
    b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    mPendingImage.push_back(b);
}

void CommandList::flushBarriers() {
    if (mPendingBuffer.empty() && mPendingImage.empty()) return;
    VkDependencyInfo di{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    di.bufferMemoryBarrierCount = uint32_t(mPendingBuffer.size());
    di.pBufferMemoryBarriers = mPendingBuffer.data();
    di.imageMemoryBarrierCount = uint32_t(mPendingImage.size());
    di.pImageMemoryBarriers = mPendingImage.data();
    vkCmdPipelineBarrier2(mCmd, &di);
    mBarrierCount += uint32_t(mPendingBuffer.size() + mPendingImage.size());
    mPendingBuffer.clear();
    mPendingImage.clear();
}

std::pair<Buffer*, uint64_t> CommandList::allocateUniform(const void* data, uint64_t size) {
    const uint64_t align = std::max<uint64_t>(mDevice->info().minUniformBufferOffsetAlignment, 16);
    UniformChunk* chunk = nullptr;
    for (auto& c : mUniformChunks)
        if (alignUp(c.used, align) + size <= c.buffer->size()) {
            chunk = &c;
            break;
        }
    if (!chunk) {
        uint64_t chunkSize = std::max(kUniformChunkSize, alignUp(size, align));
        mUniformChunks.push_back({mDevice->createBuffer({chunkSize, MemoryType::Upload, mName + ".uniforms"}), 0});
        chunk = &mUniformChunks.back();
    }
    uint64_t offset = alignUp(chunk->used, align);
    chunk->buffer->write(data, size, offset);
    chunk->used = offset + size;
    return {chunk->buffer.get(), offset};
}

VkDescriptorSet CommandList::allocateSet(VkDescriptorSetLayout layout) {
    VkDevice dev = mDevice->vkDevice();
    for (;;) {
        if (mActiveDescriptorPool == mDescriptorPools.size()) {
            const VkDescriptorPoolSize sizes[] = {
                {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1024}, {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 256},
                {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 512},   {VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE, 256},
                {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 256}, {VK_DESCRIPTOR_TYPE_SAMPLER, 64},
            };
            VkDescriptorPoolCreateInfo pi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
            pi.maxSets = 256;
            pi.poolSizeCount = uint32_t(std::size(sizes));
            pi.pPoolSizes = sizes;
            VkDescriptorPool pool;
            VK_CHECK(vkCreateDescriptorPool(dev, &pi, nullptr, &pool));
            mDescriptorPools.push_back(pool);
        }
        VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
        ai.descriptorPool = mDescriptorPools[mActiveDescriptorPool];
        ai.descriptorSetCount = 1;
        ai.pSetLayouts = &layout;
        VkDescriptorSet set;
        VkResult r = vkAllocateDescriptorSets(dev, &ai, &set);
        if (r == VK_SUCCESS) return set;
        if (r != VK_ERROR_OUT_OF_POOL_MEMORY && r != VK_ERROR_FRAGMENTED_POOL) VK_CHECK(r);
        mActiveDescriptorPool++;
    }
}

void CommandList::dispatch(ShaderVars& vars, uint32_t gx, uint32_t gy, uint32_t gz) {
    ensureRecording();
    vars.checkComplete();
    const ComputePipeline& pipeline = vars.pipeline();
    const auto& refl = pipeline.reflection();
    keepAlive(vars.pipelinePtr());

    // A texture bound for storage anywhere in this dispatch is in GENERAL; one only sampled is read-only optimal.
    const auto& slots = vars.slots();
    auto layoutFor = [&](const Texture* t) {
        for (size_t i = 0; i < refl.bindings.size(); ++i)
            if (refl.bindings[i].kind == BindingKind::StorageImage)
                for (const auto& other : slots[i].textures)
                    if (other.get() == t) return VK_IMAGE_LAYOUT_GENERAL;
        return VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    };

    // Barriers for every bound resource, from its declared access.
    for (size_t i = 0; i < refl.bindings.size(); ++i) {
        const auto& b = refl.bindings[i];
        for (uint32_t e = 0; e < b.count; ++e) {
            switch (b.kind) {
                case BindingKind::StorageBuffer: {
                    VkAccessFlags2 a = (b.readable ? VK_ACCESS_2_SHADER_STORAGE_READ_BIT : 0) |
                                       (b.writable ? VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT : 0);
                    track(*slots[i].buffers[e], kCompute, a, b.writable);
                    break;
                }
                case BindingKind::UniformBuffer:
                    if (slots[i].buffers[e]) {
                        track(*slots[i].buffers[e], kCompute, VK_ACCESS_2_UNIFORM_READ_BIT, false);
                    }
                    break;
                case BindingKind::StorageImage: {
                    VkAccessFlags2 a = (b.readable ? VK_ACCESS_2_SHADER_STORAGE_READ_BIT : 0) |
                                       (b.writable ? VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT : 0);
                    track(*slots[i].textures[e], kCompute, a, b.writable, VK_IMAGE_LAYOUT_GENERAL);
                    break;
                }
                case BindingKind::SampledImage:
                case BindingKind::CombinedImageSampler:
                    track(*slots[i].textures[e], kCompute, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, false,
                          layoutFor(slots[i].textures[e].get()));
                    if (slots[i].samplers[e]) keepAlive(slots[i].samplers[e]);
                    break;
                case BindingKind::Sampler: keepAlive(slots[i].samplers[e]); break;
            }
        }
    }
    flushBarriers();

    // Descriptor sets: one per set number, written from the slots.
    const auto& layouts = pipeline.vkSetLayouts();
    std::vector<VkDescriptorSet> sets(layouts.size());
    for (size_t s = 0; s < layouts.size(); ++s) sets[s] = allocateSet(layouts[s]);
    std::vector<VkWriteDescriptorSet> writes;
    std::vector<VkDescriptorBufferInfo> bufferInfos;
    std::vector<VkDescriptorImageInfo> imageInfos;
    size_t total = 0;
    for (const auto& b : refl.bindings) total += b.count;
    bufferInfos.reserve(total);
    imageInfos.reserve(total);
    for (size_t i = 0; i < refl.bindings.size(); ++i) {
        const auto& b = refl.bindings[i];
        VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        w.dstSet = sets[b.set];
        w.dstBinding = b.binding;
        w.descriptorCount = b.count;
        w.descriptorType = toVkDescriptorType(b.kind);
        if (b.kind == BindingKind::StorageBuffer || b.kind == BindingKind::UniformBuffer) {
            w.pBufferInfo = bufferInfos.data() + bufferInfos.size();
            for (uint32_t e = 0; e < b.count; ++e) {
                if (slots[i].buffers[e]) {
                    bufferInfos.push_back({slots[i].buffers[e]->vkBuffer(), 0, VK_WHOLE_SIZE});
                } else {
                    auto [buf, offset] = allocateUniform(slots[i].uniformData.data(), slots[i].uniformData.size());
                    bufferInfos.push_back({buf->vkBuffer(), offset, std::max<uint64_t>(slots[i].uniformData.size(), 16)});
                }
            }
        } else {
            w.pImageInfo = imageInfos.data() + imageInfos.size();
            for (uint32_t e = 0; e < b.count; ++e) {
                VkDescriptorImageInfo ii{};
                if (slots[i].textures[e]) ii.imageView = slots[i].textures[e]->vkView();
                if (slots[i].samplers[e]) ii.sampler = slots[i].samplers[e]->vkSampler();
                ii.imageLayout = b.kind == BindingKind::Sampler ? VK_IMAGE_LAYOUT_UNDEFINED
                                 : b.kind == BindingKind::StorageImage  ? VK_IMAGE_LAYOUT_GENERAL
                                                                        : layoutFor(slots[i].textures[e].get());
                imageInfos.push_back(ii);
            }
        }
        writes.push_back(w);
    }
    vkUpdateDescriptorSets(mDevice->vkDevice(), uint32_t(writes.size()), writes.data(), 0, nullptr);

    vkCmdBindPipeline(mCmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.vkPipeline());
    if (!sets.empty())
        vkCmdBindDescriptorSets(mCmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.vkLayout(), 0, uint32_t(sets.size()),
                                sets.data(), 0, nullptr);
    if (!vars.pushData().empty())
        vkCmdPushConstants(mCmd, pipeline.vkLayout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, uint32_t(vars.pushData().size()),
                           vars.pushData().data());
    vkCmdDispatch(mCmd, gx, gy, gz);
    mDispatchCount++;
}

void CommandList::dispatchThreads(ShaderVars& vars, uint32_t x, uint32_t y, uint32_t z) {
    auto ls = vars.pipeline().localSize();
    dispatch(vars, (x + ls[0] - 1) / ls[0], (y + ls[1] - 1) / ls[1], (z + ls[2] - 1) / ls[2]);
}

void CommandList::copyBuffer(Buffer& src, Buffer& dst, uint64_t size, uint64_t srcOffset, uint64_t dstOffset) {
    ensureRecording();
    if (srcOffset + size > src.size() || dstOffset + size > dst.size())
        fail("copy of ", size, " bytes from '", src.name(), "' to '", dst.name(), "' is out of range");
    track(src, kTransfer, VK_ACCESS_2_TRANSFER_READ_BIT, false);
    track(dst, kTransfer, VK_ACCESS_2_TRANSFER_WRITE_BIT, true);
    flushBarriers();
    VkBufferCopy region{srcOffset, dstOffset, size};
    vkCmdCopyBuffer(mCmd, src.vkBuffer(), dst.vkBuffer(), 1, &region);
}

void CommandList::copyTexture(Texture& src, Texture& dst) {
    ensureRecording();
    if (src.width() != dst.width() || src.height() != dst.height() || src.depth() != dst.depth() ||
        formatBytes(src.format()) != formatBytes(dst.format()))
        fail("copy from texture '", src.name(), "' to '", dst.name(), "': sizes or formats differ");
    if (&src == &dst) fail("copy from texture '", src.name(), "' to itself");
    track(src, kTransfer, VK_ACCESS_2_TRANSFER_READ_BIT, false, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    track(dst, kTransfer, VK_ACCESS_2_TRANSFER_WRITE_BIT, true, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
    flushBarriers();
    VkImageCopy region{};
    region.srcSubresource = region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.extent = {src.width(), src.height(), src.depth()};
    vkCmdCopyImage(mCmd, src.vkImage(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, dst.vkImage(),
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
}

void CommandList::copyTextureToBuffer(Texture& src, Buffer& dst) {
    ensureRecording();
    if (dst.size() < src.sizeBytes()) fail("buffer '", dst.name(), "' is too small for texture '", src.name(), "'");
    track(src, kTransfer, VK_ACCESS_2_TRANSFER_READ_BIT, false, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    track(dst, kTransfer, VK_ACCESS_2_TRANSFER_WRITE_BIT, true);
    flushBarriers();
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {src.width(), src.height(), src.depth()};
    vkCmdCopyImageToBuffer(mCmd, src.vkImage(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, dst.vkBuffer(), 1, &region);
}

void CommandList::copyBufferToTexture(Buffer& src, Texture& dst) {
    ensureRecording();
    if (src.size() < dst.sizeBytes()) fail("buffer '", src.name(), "' is too small for texture '", dst.name(), "'");
    track(src, kTransfer, VK_ACCESS_2_TRANSFER_READ_BIT, false);
    track(dst, kTransfer, VK_ACCESS_2_TRANSFER_WRITE_BIT, true, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
    flushBarriers();
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {dst.width(), dst.height(), dst.depth()};
    vkCmdCopyBufferToImage(mCmd, src.vkBuffer(), dst.vkImage(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
}

void CommandList::clearColor(Texture& texture, const VkClearColorValue& value) {
    ensureRecording();
    track(texture, kTransfer, VK_ACCESS_2_TRANSFER_WRITE_BIT, true, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
    flushBarriers();
    VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdClearColorImage(mCmd, texture.vkImage(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &value, 1, &range);
}

void CommandList::clearTexture(Texture& texture, std::array<float, 4> value) {
    VkClearColorValue c;
    std::memcpy(c.float32, value.data(), sizeof(c.float32));
    clearColor(texture, c);
}

void CommandList::clearTextureUint(Texture& texture, std::array<uint32_t, 4> value) {
    VkClearColorValue c;
    std::memcpy(c.uint32, value.data(), sizeof(c.uint32));
    clearColor(texture, c);
}

void CommandList::fillBuffer(Buffer& buffer, uint32_t value, uint64_t offset, uint64_t size) {
    ensureRecording();
    track(buffer, kTransfer, VK_ACCESS_2_TRANSFER_WRITE_BIT, true);
    flushBarriers();
    vkCmdFillBuffer(mCmd, buffer.vkBuffer(), offset, size, value);
}

void CommandList::uploadBuffer(Buffer& dst, const void* data, uint64_t size, uint64_t dstOffset) {
    if (size == 0) return;
    auto staging = mDevice->createBuffer({size, MemoryType::Upload, dst.name() + ".staging"});
    staging->write(data, size);
    keepAlive(staging);
    copyBuffer(*staging, dst, size, 0, dstOffset);
}

void CommandList::uploadTexture(Texture& dst, const void* data, uint64_t size) {
    if (size != dst.sizeBytes())
        fail("upload to texture '", dst.name(), "': got ", size, " bytes, expected ", dst.sizeBytes());
    auto staging = mDevice->createBuffer({size, MemoryType::Upload, dst.name() + ".staging"});
    staging->write(data, size);
    keepAlive(staging);
    copyBufferToTexture(*staging, dst);
}

void CommandList::hostReadBarrier(Buffer& buffer) {
    ensureRecording();
    track(buffer, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT, false);
    flushBarriers();
}

void CommandList::beginLabel(const std::string& label) {
    ensureRecording();
    if (!mDevice->cmdBeginLabel) return;
    VkDebugUtilsLabelEXT l{VK_STRUCTURE_TYPE_DEBUG_UTILS_LABEL_EXT};
    l.pLabelName = label.c_str();
    mDevice->cmdBeginLabel(mCmd, &l);
}

void CommandList::endLabel() {
    if (mDevice->cmdEndLabel) mDevice->cmdEndLabel(mCmd);
}

}  // namespace ghost::gpu
