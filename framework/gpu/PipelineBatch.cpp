#include "gpu/PipelineBatch.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <thread>

#include "core/Log.h"
#include "gpu/ComputePipeline.h"
#include "gpu/Device.h"
#include "gpu/PipelineCache.h"

namespace ghost::gpu {

namespace {
thread_local PipelineBatch* tInnermost = nullptr;
thread_local const Device* tInnermostDevice = nullptr;
// One per CPU core; GHOST_PIPELINE_THREADS=N overrides (ghost-bench-cold-start compares 1 with the default).
size_t buildThreads() {
    if (const char* env = std::getenv("GHOST_PIPELINE_THREADS"))
        if (int n = std::atoi(env); n > 0) return size_t(n);
    return std::max(1u, std::thread::hardware_concurrency());
}

}  // namespace

PipelineBatch::PipelineBatch(std::shared_ptr<Device> device, std::string label)
    : mDevice(std::move(device)), mLabel(std::move(label)), mOuter(tInnermost) {
    tInnermost = this;
    tInnermostDevice = mDevice.get();
}

PipelineBatch::~PipelineBatch() { close(); }

PipelineBatch* PipelineBatch::current(const Device& device) {
    // Only the innermost batch takes pipelines; one for another device lets them build at once.
    return tInnermost && tInnermostDevice == &device ? tInnermost : nullptr;
}

void PipelineBatch::defer(const std::shared_ptr<ComputePipeline>& pipeline) { mPending.push_back(pipeline); }

void PipelineBatch::close() {
    if (!mOpen) return;
    mOpen = false;
    tInnermost = mOuter;
    tInnermostDevice = mOuter ? mOuter->mDevice.get() : nullptr;
}

PipelineBatchStats PipelineBatch::finish() {
    close();
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<std::shared_ptr<ComputePipeline>> pipelines;
    for (auto& w : mPending)
        if (auto p = w.lock()) pipelines.push_back(std::move(p));
    mPending.clear();
    PipelineBatchStats stats;
    stats.pipelines = pipelines.size();
    PipelineCache& cache = mDevice->pipelineCache();
    for (const auto& p : pipelines) stats.newToDevice += cache.knows(p->cacheKey()) ? 0 : 1;
    if (stats.newToDevice > 0) {
        // Measured (ghost-bench-cold-start): lavapipe turns SPIR-V into NIR here and compiles machine code at
        // the first dispatch, with the LLVM code cached by Mesa (MESA_SHADER_CACHE_DIR), not in the pipeline cache.
        const bool lavapipe = mDevice->info().driverName.find("llvmpipe") != std::string::npos;
        log::info("compiling ", stats.newToDevice, stats.newToDevice == 1 ? " kernel" : " kernels", " for ", mLabel,
                  " (first run on this device; cached afterwards)",
                  lavapipe ? ": lavapipe compiles their machine code at the first dispatch, so the first frame "
                             "takes longer..."
                           : "...");
    }
    // vkCreateComputePipelines is thread-safe with a pipeline cache the driver synchronizes (the default).
    const size_t threads = std::min<size_t>(pipelines.size(), buildThreads());
    std::atomic<size_t> next{0};
    std::exception_ptr firstError;
    std::mutex errorMutex;
    auto work = [&] {
        for (size_t i = next++; i < pipelines.size(); i = next++) {
            try {
                pipelines[i]->build();
            } catch (...) {
                std::lock_guard lock(errorMutex);
                if (!firstError) firstError = std::current_exception();
            }
        }
    };
    std::vector<std::thread> pool;
    for (size_t t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
    stats.wallMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (stats.newToDevice > 0) cache.save();
    if (firstError) std::rethrow_exception(firstError);
    if (stats.pipelines > 0)
        log::debug(mLabel, ": built ", stats.pipelines, " pipelines in ", stats.wallMs, " ms on ", threads, " threads");
    return stats;
}

}  // namespace ghost::gpu
