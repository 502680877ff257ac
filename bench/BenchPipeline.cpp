// bench-pipeline: what the shader pipeline costs, measured side by side in one run on the chosen device:
// a cold compile with the spirv-tools optimizer, a cold compile without it, and a warm on-disk cache hit,
// each followed by vkCreateComputePipelines, and the first dispatch of each (driver-side JIT included).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <unistd.h>

#include "core/Cli.h"
#include "core/Error.h"
#include "gpu/Gpu.h"

using namespace ghost;
namespace fs = std::filesystem;

namespace {

struct Sample {
    double compileMs = 0, optimizeMs = 0, createMs = 0, dispatchMs = 0, totalMs = 0;
    bool cacheHit = false;
    size_t words = 0;
};

Sample measure(gpu::DevicePtr device, const fs::path& cacheDir, bool optimize) {
    device->shaderCompiler().setCacheDir(cacheDir);
    auto t0 = std::chrono::steady_clock::now();
    auto p = gpu::ComputePipeline::create(device, {fs::path(GHOST_SOURCE_DIR) / "bench/shaders/heavy.comp", {}, {}, optimize});
    auto t1 = std::chrono::steady_clock::now();
    gpu::TextureDesc td;
    td.width = td.height = 64;
    auto img = device->createTexture(td);
    gpu::ShaderVars v(p);
    v["gOutput"] = img;
    uint32_t size[2] = {64, 64};
    v["pc"]["size"] = size;
    v["pc"]["frame"] = 0u;
    v["pc"]["densityScale"] = 4.0f;
    auto cmd = device->createCommandList("bench");
    cmd->dispatchThreads(v, 64, 64);
    device->submitAndWait(*cmd);
    auto t2 = std::chrono::steady_clock::now();
    Sample s;
    s.compileMs = p->shader().compileMs;
    s.optimizeMs = p->shader().optimizeMs;
    s.createMs = p->pipelineCreateMs();
    s.cacheHit = p->shader().cacheHit;
    s.words = p->shader().spirv.size();
    s.totalMs = std::chrono::duration<double, std::milli>(t1 - t0).count();
    s.dispatchMs = std::chrono::duration<double, std::milli>(t2 - t1).count();
    return s;
}

void print(const char* label, const Sample& s) {
    std::printf("%-28s %9.1f %9.1f %12.1f %10.1f %12.1f %8zu %s\n", label, s.compileMs, s.optimizeMs, s.createMs,
                s.totalMs, s.dispatchMs, s.words, s.cacheHit ? "hit" : "miss");
}

}  // namespace

int main(int argc, char** argv) {
    try {
        std::string deviceName;
        Cli cli("bench-pipeline", "Pipeline creation time with and without the SPIR-V optimizer, and with a warm cache.");
        cli.option("--device", deviceName, "NAME", "device name substring");
        if (!cli.parse(argc, argv)) return 0;
        gpu::DeviceDesc desc;
        desc.nameFilter = deviceName;
        desc.quiet = true;
        auto device = gpu::Device::create(desc);
        fs::path root = fs::temp_directory_path() / ("ghost_bench_pipeline_" + std::to_string(::getpid()));
        fs::remove_all(root);
        std::printf("device: %s\n", device->info().summary().c_str());
        std::printf("%-28s %9s %9s %12s %10s %12s %8s %s\n", "case", "glslang", "spv-opt", "vkCreate(ms)", "total(ms)",
                    "1st disp(ms)", "words", "cache");
        Sample opt = measure(device, root / "opt", true);
        print("cold, optimized", opt);
        Sample warm = measure(device, root / "opt", true);
        print("warm cache, optimized", warm);
        Sample raw = measure(device, root / "raw", false);
        print("cold, unoptimized", raw);
        std::printf("ratio vkCreate unoptimized / optimized: %.1fx; cold / warm total: %.1fx\n",
                    raw.createMs / std::max(opt.createMs, 1e-3), opt.totalMs / std::max(warm.totalMs, 1e-3));
        fs::remove_all(root);
        return 0;
    } catch (const Error& e) {
        std::fprintf(stderr, "bench-pipeline: %s\n", e.what());
        return 1;
    }
}
