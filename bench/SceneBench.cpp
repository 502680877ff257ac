// ghost-bench-scene: per asset, the CPU side of scene loading: VDB read, NanoVDB conversion and majorant build
// times (with NanoVDB buffer sizes), glTF load and BVH build times, and CPU closest-hit rays per second (the
// reference the GPU traversal will be compared to). Usage: ghost-bench-scene [--repeat N]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "core/Error.h"
#include "scene/BVH.h"
#include "scene/Mesh.h"
#include "scene/SceneFile.h"
#include "scene/VdbFile.h"

using namespace ghost;
namespace fs = std::filesystem;

namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

struct VdbAsset {
    fs::path file;
    std::vector<std::string> grids;
};

void benchVdb(const VdbAsset& a, int repeat) {
    double read = 1e30, convert = 1e30, majorant = 1e30;
    uint64_t bytes = 0, voxels = 0;
    for (int r = 0; r < repeat; ++r) {
        VdbLoadOptions o;
        o.majorantGrid = a.grids[0];
        o.maxGridBytes = ~uint64_t(0);
        VdbLoadResult res = loadVdbGrids(a.file, a.grids, o);
        read = std::min(read, res.readSeconds), convert = std::min(convert, res.convertSeconds);
        majorant = std::min(majorant, res.majorantSeconds);
        bytes = voxels = 0;
        for (const NanoGrid& g : res.grids) bytes += g.sizeBytes(), voxels += g.activeVoxelCount();
    }
    std::printf("%-34s %10llu %9.1f %10.1f %10.1f %10.1f\n", a.file.filename().c_str(), (unsigned long long)voxels,
                double(bytes) / (1 << 20), read * 1e3, convert * 1e3, majorant * 1e3);
}

void benchMesh(const fs::path& file, int repeat) {
    double load = 1e30, build = 1e30;
    TriangleMesh mesh;
    BVH bvh;
    for (int r = 0; r < repeat; ++r) {
        double t0 = now();
        mesh = loadGltf(file);
        double t1 = now();
        bvh = BVH::build(mesh);
        double t2 = now();
        load = std::min(load, t1 - t0), build = std::min(build, t2 - t1);
    }
    // Closest-hit rays from around the bounds toward random interior points.
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> u(0.f, 1.f);
    const Bounds3f b = mesh.bounds();
    const int rays = 200000;
    std::vector<Ray> batch(rays);
    for (Ray& ray : batch) {
        float3 target = b.pMin + b.diagonal() * float3{u(rng), u(rng), u(rng)};
        float3 origin = b.pMin + b.diagonal() * float3{u(rng), u(rng), u(rng)};
        ray = {origin, normalize(target - origin + float3{1e-4f, 0, 0})};
    }
    double t0 = now();
    size_t hits = 0;
    for (const Ray& ray : batch) hits += bvh.closestHit(ray).hit();
    double dt = now() - t0;
    std::printf("%-34s %10zu %9zu %10.2f %10.2f %10.2f  (%zu hits)\n", file.filename().c_str(), mesh.triangleCount(),
                bvh.nodes().size(), load * 1e3, build * 1e3, double(rays) / dt / 1e6, hits);
}

}  // namespace

int main(int argc, char** argv) {
    try {
        int repeat = 3;
        for (int i = 1; i < argc; ++i) {
            std::string a = argv[i];
            if (a == "--repeat" && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
            else fail("ghost-bench-scene: unknown argument '", a, "' (usage: ghost-bench-scene [--repeat N])");
        }
        const fs::path shared = defaultSharedDir() / "assets", gen = defaultGeneratedDir();
        std::vector<VdbAsset> vdbs = {{shared / "vdb/wdas_cloud_sixteenth.vdb", {"density"}},
                                      {shared / "vdb/embergen_fire_a_50.vdb", {"flames", "temperature"}},
                                      {shared / "vdb/embergen_fire_seq/embergen_fire_a_31.vdb", {"flames", "temperature"}},
                                      {shared / "vdb/vpt_dragon_fog.vdb", {"density"}},
                                      {gen / "smoke_plume.vdb", {"density"}},
                                      {gen / "fog_anim_0000.vdb", {"density"}},
                                      {gen / "cornell_fog.vdb", {"density"}},
                                      {gen / "cloud_128.vdb", {"density"}},
                                      {gen / "cloud_512.vdb", {"density"}}};
        std::printf("best of %d runs; GPU upload and GPU rays/s come with framework/gpu\n\n", repeat);
        std::printf("%-34s %10s %9s %10s %10s %10s\n", "volume", "voxels", "nano MiB", "read ms", "to-nano ms", "majorant ms");
        for (const VdbAsset& a : vdbs) benchVdb(a, repeat);
        std::printf("\n%-34s %10s %9s %10s %10s %10s\n", "mesh", "triangles", "nodes", "load ms", "BVH ms", "CPU Mray/s");
        for (const fs::path& m : {shared / "gltf/cornell_box_007renderer/cornell_box.gltf", gen / "street.glb",
                                  gen / "fog_surfaces.gltf"})
            benchMesh(m, repeat);
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
}
