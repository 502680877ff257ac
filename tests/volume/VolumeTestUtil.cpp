// VolumeTestUtil: scenes with pyramids, kernels and rays for the volume tests.
#include "VolumeTestUtil.h"

#include <openvdb/openvdb.h>

#include <map>

namespace ghost::test {

namespace fs = std::filesystem;

fs::path writeBoxVdb(const std::string& file, int3 lo, int3 hi, float voxel,
                     const std::function<float(int, int, int)>& fn) {
    openvdb::initialize();
    auto grid = openvdb::FloatGrid::create(0.f);
    grid->setName("density");
    grid->setGridClass(openvdb::GRID_FOG_VOLUME);
    grid->setTransform(openvdb::math::Transform::createLinearTransform(double(voxel)));
    auto acc = grid->getAccessor();
    for (int k = lo.z; k <= hi.z; ++k)
        for (int j = lo.y; j <= hi.y; ++j)
            for (int i = lo.x; i <= hi.x; ++i)
                if (float v = fn(i, j, k); v != 0.f) acc.setValue(openvdb::Coord(i, j, k), v);
    static fs::path folder = tempDir("volume_assets");
    fs::path p = folder / file;
    openvdb::io::File f(p.string());
    f.write({grid});
    f.close();
    return p;
}

fs::path volumeScene(const std::string& name, const fs::path& vdb, float densityScale, const std::string& extra) {
    return writeSceneFile(name, R"({"volumes": [{"name": "v", "file": ")" + vdb.string() + R"(", "densityScale": )" +
                                    std::to_string(densityScale) + extra +
                                    R"(}], "environment": {"color": [1, 1, 1]}})");
}

PyramidScene loadPyramidScene(const fs::path& file, DensityPyramidOptions options) {
    PyramidScene s;
    s.scene = Scene::load(file, testSceneLoadOptions());
    s.gpu = SceneGpu::create(gpuDevice(), *s.scene);
    s.pyramid = std::make_unique<DensityPyramid>(gpuDevice(), *s.gpu, options);
    advance(s, 0.0, 0);
    return s;
}

PyramidScene& shippedPyramidScene(const std::string& name) {
    static std::map<std::string, PyramidScene> cache;
    auto it = cache.find(name);
    if (it == cache.end()) it = cache.emplace(name, loadPyramidScene(shippedScene(name))).first;
    return it->second;
}

bool advance(PyramidScene& s, double time, uint64_t frame) {
    s.gpu->update(s.scene->update(time, uint32_t(frame)));
    auto cmd = gpuDevice()->createCommandList("volume.pyramid");
    const bool built = s.pyramid->update(*cmd, frame);
    gpuDevice()->submitAndWait(*cmd);
    return built;
}

std::vector<float> readLevel(const DensityPyramid& p, PyramidCopy copy, uint32_t volume, uint32_t level) {
    const PyramidLayout& layout = copy == PyramidCopy::PreviousDensity ? p.previousLayout() : p.layout();
    const PyramidLevel& l = layout.volumes.at(volume).levels.at(level);
    std::vector<uint8_t> bytes = gpuDevice()->readback(*p.buffer(copy));
    const uint64_t offset = copy == PyramidCopy::Conservative ? l.conservativeOffset : l.densityOffset;
    std::vector<float> out(l.voxelCount());
    std::memcpy(out.data(), bytes.data() + 4 * offset, out.size() * 4);
    return out;
}

gpu::ComputePipelinePtr volumeKernel(const std::string& file) {
    // One pipeline per kernel and process: lavapipe compiles a pipeline at its first dispatch, and these are big.
    static std::map<std::string, gpu::ComputePipelinePtr> cache;
    auto& k = cache[file];
    if (!k)
        k = gpu::ComputePipeline::create(
            gpuDevice(), {fs::path(GHOST_SOURCE_DIR) / "tests/volume/kernels" / file, {}, {}, true}, file);
    return k;
}

void dispatchVolumeKernel(gpu::ShaderVars& vars, const PyramidScene& s, uint32_t threads) {
    s.pyramid->bind(vars);
    dispatchWithScene(vars, *s.gpu, threads);
}

std::vector<Vec4> packRays(const std::vector<Ray>& rays) {
    std::vector<Vec4> out;
    for (const Ray& r : rays) {
        out.push_back({r.o.x, r.o.y, r.o.z, r.tMin});
        out.push_back({r.d.x, r.d.y, r.d.z, r.tMax});
    }
    return out;
}

}  // namespace ghost::test
