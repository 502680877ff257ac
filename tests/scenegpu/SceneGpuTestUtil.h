// SceneGpuTestUtil: what the scene GPU tests share: scenes loaded and uploaded once per process, test kernels
// from tests/scenegpu/kernels, typed buffer upload/readback, and one synchronous dispatch with the scene bound.
#pragma once

#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "GpuTestEnv.h"
#include "core/File.h"
#include "scene/Scene.h"
#include "scene/SceneGpu.h"

namespace ghost::test {

struct GpuScene {
    std::unique_ptr<Scene> scene;
    std::shared_ptr<SceneGpu> gpu;
};

inline std::filesystem::path shippedScene(const std::string& name) {
    return std::filesystem::path(GHOST_SOURCE_DIR) / "scenes" / name;
}

// Loads (sequences wait for their frames, so updates are deterministic) and uploads a scene once per process.
inline GpuScene& gpuScene(const std::filesystem::path& file) {
    static std::map<std::string, GpuScene> cache;
    auto it = cache.find(file.string());
    if (it != cache.end()) return it->second;
    SceneLoadOptions o;
    o.volume.waitForFrames = true;
    o.volume.maxGridBytes = gpuDevice()->info().maxStorageBufferRange;
    GpuScene s;
    s.scene = Scene::load(file, o);
    s.gpu = SceneGpu::create(gpuDevice(), *s.scene);
    return cache.emplace(file.string(), std::move(s)).first->second;
}

// A scene file written from JSON text into a temporary folder (for single-asset scenes).
inline std::filesystem::path writeSceneFile(const std::string& name, const std::string& json) {
    static std::filesystem::path keep;  // tempDir clears its folder: make it once per process
    if (keep.empty()) keep = tempDir("scenegpu_files");
    std::filesystem::path p = keep / name;
    writeTextFile(p, json);
    return p;
}

inline gpu::ComputePipelinePtr sceneTestKernel(const std::string& file) {
    return gpu::ComputePipeline::create(
        gpuDevice(), {std::filesystem::path(GHOST_SOURCE_DIR) / "tests/scenegpu/kernels" / file, {}, {}, true}, file);
}

template <typename T>
gpu::BufferPtr toGpu(const std::vector<T>& data, const std::string& name) {
    auto b = gpuDevice()->createBuffer({std::max<uint64_t>(16, data.size() * sizeof(T)), gpu::MemoryType::DeviceLocal, name});
    if (!data.empty()) gpuDevice()->upload(*b, data.data(), data.size() * sizeof(T));
    return b;
}

inline gpu::BufferPtr outputBuffer(uint64_t bytes, const std::string& name) {
    return gpuDevice()->createBuffer({std::max<uint64_t>(16, bytes), gpu::MemoryType::DeviceLocal, name});
}

template <typename T>
std::vector<T> fromGpu(const gpu::BufferPtr& b, size_t count) {
    std::vector<uint8_t> bytes = gpuDevice()->readback(*b);
    std::vector<T> out(count);
    std::memcpy(out.data(), bytes.data(), count * sizeof(T));
    return out;
}

// Binds the scene, then dispatches `threads` threads and waits.
inline void dispatchWithScene(gpu::ShaderVars& vars, const SceneGpu& scene, uint32_t threads) {
    scene.bind(vars);
    auto cmd = gpuDevice()->createCommandList("scenegpu.test");
    cmd->dispatchThreads(vars, threads);
    gpuDevice()->submitAndWait(*cmd);
}

struct Vec4 {
    float x = 0, y = 0, z = 0, w = 0;
};

}  // namespace ghost::test
