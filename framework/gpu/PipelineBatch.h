// PipelineBatch: builds a group of pipelines together. While a batch is open on a thread for a device,
// ComputePipeline::create on that thread defers the driver's vkCreateComputePipelines; finish() says how many of
// them are new to this device ("compiling N kernels (first run on this device; cached afterwards)..."), builds
// them on parallel threads through the device's PipelineCache, and saves the cache. A pipeline used before
// finish() builds itself at that use. The render graph compiles each plan inside one batch.
//
//   gpu::PipelineBatch batch(device, "graph 'ghost_restir'");
//   ... passes create their kernels ...
//   batch.finish();   // when an exception skips it, the destructor closes the batch and its pipelines build
//                     // at their first use
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace ghost::gpu {

class Device;
class ComputePipeline;

struct PipelineBatchStats {
    size_t pipelines = 0;  // built by finish()
    size_t newToDevice = 0;
    double wallMs = 0;     // finish() from start to end
};

class PipelineBatch {
public:
    PipelineBatch(std::shared_ptr<Device> device, std::string label);
    ~PipelineBatch();
    PipelineBatch(const PipelineBatch&) = delete;
    PipelineBatch& operator=(const PipelineBatch&) = delete;

    // The batch open on this thread for `device`, or null.
    static PipelineBatch* current(const Device& device);
    void defer(const std::shared_ptr<ComputePipeline>& pipeline);
    // Builds every deferred pipeline (throws the first driver error after all threads end). Closes the batch.
    PipelineBatchStats finish();

private:
    void close();
    std::shared_ptr<Device> mDevice;
    std::string mLabel;
    std::vector<std::weak_ptr<ComputePipeline>> mPending;
    PipelineBatch* mOuter = nullptr;
    bool mOpen = true;
};

}  // namespace ghost::gpu
