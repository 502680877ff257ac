// SceneGpuTestUtil: what the scene GPU tests share: scenes loaded and uploaded once per process, test kernels
// from tests/scenegpu/kernels and one synchronous dispatch with the scene bound (typed buffer upload and readback
// are GpuTestEnv.h's).
#pragma once

#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <random>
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

// How GPU tests load scenes: sequences wait for their frames (updates are deterministic), grids up to the
// device's storage-buffer range.
inline SceneLoadOptions testSceneLoadOptions() {
    SceneLoadOptions o;
    o.volume.waitForFrames = true;
    o.volume.maxGridBytes = gpuDevice()->info().maxStorageBufferRange;
    return o;
}

// Loads and uploads a scene once per process.
inline GpuScene& gpuScene(const std::filesystem::path& file) {
    static std::map<std::string, GpuScene> cache;
    auto it = cache.find(file.string());
    if (it != cache.end()) return it->second;
    GpuScene s;
    s.scene = Scene::load(file, testSceneLoadOptions());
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

// Rays from around the bounds through random interior points; every 4th starts inside, every 3rd ends at its
// target, every 5th starts a quarter of the way there.
inline std::vector<Ray> randomRaysThrough(const Bounds3f& b, uint32_t count, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.f, 1.f);
    std::vector<Ray> rays;
    for (uint32_t i = 0; i < count; ++i) {
        float3 target = b.pMin + b.diagonal() * float3{u(rng), u(rng), u(rng)};
        float3 origin = b.centroid() + normalize(float3{u(rng) - 0.5f, u(rng) - 0.5f, u(rng) - 0.5f}) * length(b.diagonal());
        if (i % 4 == 0) origin = b.pMin + b.diagonal() * float3{u(rng), u(rng), u(rng)};
        Ray ray{origin, normalize(target - origin), 0.f, kInf};
        if (i % 3 == 0) ray.tMax = length(target - origin);
        if (i % 5 == 0) ray.tMin = 0.25f * length(target - origin);
        rays.push_back(ray);
    }
    return rays;
}

}  // namespace ghost::test
