// VolumeTestUtil: what the volume tests share: procedural VDB grids over any index box, scenes loaded and uploaded
// with their density pyramid built (shipped ones cached per process), pyramid levels read back, test kernels from
// tests/volume/kernels, rays packed for kernels, and one synchronous dispatch with scene and pyramid bound.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "SceneGpuTestUtil.h"
#include "scene/DensityPyramid.h"

namespace ghost::test {

// An OpenVDB file with one float grid "density" over the inclusive index box [lo, hi] (voxel size `voxel`),
// values fn(i, j, k); zero values stay inactive.
std::filesystem::path writeBoxVdb(const std::string& file, int3 lo, int3 hi, float voxel,
                                  const std::function<float(int, int, int)>& fn);

// A scene file with one volume from `vdb` (densityScale, then any extra volume keys as JSON text).
std::filesystem::path volumeScene(const std::string& name, const std::filesystem::path& vdb, float densityScale,
                                  const std::string& extraVolumeKeys = "");

struct PyramidScene {
    std::unique_ptr<Scene> scene;
    std::shared_ptr<SceneGpu> gpu;
    std::unique_ptr<DensityPyramid> pyramid;
};

// Loads (sequences wait for their frames), uploads and builds the pyramid for frame 0.
PyramidScene loadPyramidScene(const std::filesystem::path& file, DensityPyramidOptions options = {});
// A shipped scene with its pyramid (default options), loaded once per process.
PyramidScene& shippedPyramidScene(const std::string& name);
// Advances the scene to `time` as a renderer does (Scene::update, SceneGpu::update) and updates the pyramid for
// rendered frame `frame`; waits. Returns what DensityPyramid::update returned.
bool advance(PyramidScene& s, double time, uint64_t frame);

// One level of one volume of a copy, read back from the GPU (layout: the copy's own).
std::vector<float> readLevel(const DensityPyramid& p, PyramidCopy copy, uint32_t volume, uint32_t level);

// A kernel of tests/volume/kernels, made once per process.
gpu::ComputePipelinePtr volumeKernel(const std::string& file);
// Binds scene and pyramid, dispatches `threads` threads and waits.
void dispatchVolumeKernel(gpu::ShaderVars& vars, const PyramidScene& s, uint32_t threads);

// Two vec4 per ray: (o, tMin), (d, tMax).
std::vector<Vec4> packRays(const std::vector<Ray>& rays);

}  // namespace ghost::test
