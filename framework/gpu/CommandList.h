// CommandList: records compute dispatches, copies, clears and fills into one Vulkan command buffer, and inserts
// the barriers they need from each resource's tracked last access (synchronization2): read-after-write and
// write-after-write get a memory dependency, write-after-read an execution dependency, read-after-read nothing.
// Textures change layout as they are used: GENERAL for storage access, SHADER_READ_ONLY_OPTIMAL when only
// sampled, TRANSFER_SRC/DST_OPTIMAL for copies and clears; a layout change is planned like a write.
// Every resource a command touches is kept alive until the submission completes.
// Uniform-block data and staging copies live in memory the list owns until its submission completes.
#pragma once

#include <vulkan/vulkan.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace ghost::gpu {

class Device;
class Buffer;
class Texture;
class Resource;
class ShaderVars;

// How far a command list's submissions have got; shared so that a GpuTimer can ask without holding the list.
struct SubmissionTracker {
    VkDevice device = VK_NULL_HANDLE;
    VkFence fence = VK_NULL_HANDLE;  // null once the list is destroyed (everything is complete then)
    uint64_t submitted = 0;
    uint64_t completed = 0;
    // Submissions known complete, polling the fence without waiting.
    uint64_t poll();
    // Blocks until submission n is complete (a later submission's fence covers earlier ones on one queue).
    void wait(uint64_t n);
};

class CommandList {
public:
    CommandList(std::shared_ptr<Device> device, std::string name);
    ~CommandList();
    CommandList(const CommandList&) = delete;
    CommandList& operator=(const CommandList&) = delete;

    // Starts recording again (waits for the previous submission first). A new list is already recording.
    void reset();

    void dispatch(ShaderVars& vars, uint32_t groupsX, uint32_t groupsY = 1, uint32_t groupsZ = 1);
    // Dispatches enough workgroups to cover the given number of threads, from the program's local size.
    void dispatchThreads(ShaderVars& vars, uint32_t threadsX, uint32_t threadsY = 1, uint32_t threadsZ = 1);

    void copyBuffer(Buffer& src, Buffer& dst, uint64_t size, uint64_t srcOffset = 0, uint64_t dstOffset = 0);
    void copyTexture(Texture& src, Texture& dst);
    void copyTextureToBuffer(Texture& src, Buffer& dst);
    void copyBufferToTexture(Buffer& src, Texture& dst);
    void clearTexture(Texture& texture, std::array<float, 4> value);
    void clearTextureUint(Texture& texture, std::array<uint32_t, 4> value);
    void fillBuffer(Buffer& buffer, uint32_t value, uint64_t offset = 0, uint64_t size = VK_WHOLE_SIZE);
    // Copies host data through a staging buffer owned by this list.
    void uploadBuffer(Buffer& dst, const void* data, uint64_t size, uint64_t dstOffset = 0);
    void uploadTexture(Texture& dst, const void* data, uint64_t size);
    // Makes transfer writes to a readback buffer visible to the host.
    void hostReadBarrier(Buffer& buffer);

    // Debug-utils labels (shown by RenderDoc and in validation messages) when validation is on.
    void beginLabel(const std::string& label);
    void endLabel();
    // Keeps an object alive until this list's submission completes.
    void keepAlive(std::shared_ptr<void> object) { mKeepAlive.push_back(std::move(object)); }

    // Turns automatic barriers off. Only for the test that shows synchronization validation catches a hazard.
    void setAutomaticBarriers(bool enabled) { mAutomaticBarriers = enabled; }

    // Barriers recorded since the last reset (tests check the tracker with it).
    uint32_t barrierCount() const { return mBarrierCount; }
    uint32_t dispatchCount() const { return mDispatchCount; }
    const std::string& name() const { return mName; }

    // Blocks until the last submission completes (no-op when nothing is in flight).
    void wait();
    bool isComplete() const;
    const std::shared_ptr<SubmissionTracker>& tracker() const { return mTracker; }

    // framework/gpu internals.
    void submitTo(VkQueue queue);
    // The same, waiting on and signalling binary semaphores (either may be null; Device::submit with semaphores).
    void submitTo(VkQueue queue, const VkSemaphoreSubmitInfo* wait, const VkSemaphoreSubmitInfo* signal);
    VkCommandBuffer vkCommandBuffer() const { return mCmd; }
    void track(Buffer& buffer, VkPipelineStageFlags2 stage, VkAccessFlags2 access, bool write);
    void track(Texture& texture, VkPipelineStageFlags2 stage, VkAccessFlags2 access, bool write, VkImageLayout layout);
    void flushBarriers();

private:
    struct UniformChunk {
        std::shared_ptr<Buffer> buffer;
        uint64_t used = 0;
    };
    // Returns (buffer, offset) of `size` bytes of host-visible memory that lives until completion.
    std::pair<Buffer*, uint64_t> allocateUniform(const void* data, uint64_t size);
    VkDescriptorSet allocateSet(VkDescriptorSetLayout layout);
    void clearColor(Texture& texture, const VkClearColorValue& value);
    void ensureRecording();
    // Computes the barrier a new access needs; returns false when none is needed.
    bool plan(Resource& r, VkPipelineStageFlags2 stage, VkAccessFlags2 access, bool write, VkImageLayout layout,
              VkPipelineStageFlags2& srcStage, VkAccessFlags2& srcAccess, VkImageLayout& oldLayout);

    std::shared_ptr<Device> mDevice;
    std::string mName;
    VkCommandPool mPool = VK_NULL_HANDLE;
    VkCommandBuffer mCmd = VK_NULL_HANDLE;
    VkFence mFence = VK_NULL_HANDLE;
    bool mRecording = false;
    bool mInFlight = false;
    std::vector<VkDescriptorPool> mDescriptorPools;
    size_t mActiveDescriptorPool = 0;
    std::vector<UniformChunk> mUniformChunks;
    std::vector<std::shared_ptr<void>> mKeepAlive;
    std::vector<VkBufferMemoryBarrier2> mPendingBuffer;
    std::vector<VkImageMemoryBarrier2> mPendingImage;
    uint32_t mBarrierCount = 0;
    uint32_t mDispatchCount = 0;
    bool mAutomaticBarriers = true;
    std::shared_ptr<SubmissionTracker> mTracker = std::make_shared<SubmissionTracker>();
};

}  // namespace ghost::gpu
