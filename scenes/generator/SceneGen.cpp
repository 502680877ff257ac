// ghost-scene-gen: writes the procedural assets of the shipped scenes (scenes/*.json refer to them as
// ${GENERATED}/<file>) from fixed seeds, so a fresh machine needs no download. Usage:
//   ghost-scene-gen --out <dir> [--only <name>]
// Files: default_fog.vdb + default_ground.gltf, smoke_plume.vdb + plume_ground.gltf, fog_anim_0000..0007.vdb +
// fog_surfaces.gltf, street.glb, cloud_128.vdb, cloud_512.vdb (half storage), cornell_fog.vdb.
#include <openvdb/openvdb.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <functional>
#include <thread>

#include "GltfWriter.h"
#include "Noise.h"
#include "core/Error.h"
#include "core/File.h"

namespace fs = std::filesystem;
using namespace ghost;
using namespace ghost::gen;

namespace {

struct GridSpec {
    std::string name = "density";
    int3 dims;          // voxels per axis
    float voxelSize = 1;
    float3 origin;      // world position of voxel (0,0,0)'s centre
    bool half = false;  // store as half floats
};

using DensityFn = std::function<float(float3)>;
using BoundsTest = std::function<bool(const Bounds3f&)>;  // false: the box is certainly empty

// Evaluates `density` at voxel centres in 8^3 blocks on all cores; values below 1e-3 stay inactive.
openvdb::FloatGrid::Ptr makeGrid(const GridSpec& spec, const DensityFn& density, const BoundsTest& mayBeNonZero) {
    struct Block {
        openvdb::Coord origin;
        std::vector<float> values;
    };
    const int bx = (spec.dims.x + 7) / 8, by = (spec.dims.y + 7) / 8, bz = (spec.dims.z + 7) / 8;
    const int blockCount = bx * by * bz;
    std::vector<Block> blocks(static_cast<size_t>(blockCount));
    std::atomic<int> next{0};
    auto work = [&] {
        for (int b; (b = next.fetch_add(1)) < blockCount;) {
            const int i0 = 8 * (b % bx), j0 = 8 * ((b / bx) % by), k0 = 8 * (b / (bx * by));
            Bounds3f wb;
            wb.expand(spec.origin + float3{float(i0), float(j0), float(k0)} * spec.voxelSize);
            wb.expand(spec.origin + float3{float(i0 + 7), float(j0 + 7), float(k0 + 7)} * spec.voxelSize);
            if (!mayBeNonZero(wb)) continue;
            Block& out = blocks[size_t(b)];
            out.origin = openvdb::Coord(i0, j0, k0);
            out.values.assign(512, 0.f);
            bool any = false;
            for (int i = 0; i < 8; ++i)
                for (int j = 0; j < 8; ++j)
                    for (int k = 0; k < 8; ++k) {
                        if (i0 + i >= spec.dims.x || j0 + j >= spec.dims.y || k0 + k >= spec.dims.z) continue;
                        float3 p = spec.origin + float3{float(i0 + i), float(j0 + j), float(k0 + k)} * spec.voxelSize;
                        float v = density(p);
                        if (v >= 1e-3f) out.values[size_t(i * 64 + j * 8 + k)] = v, any = true;
                    }
            if (!any) out.values.clear();
        }
    };
    std::vector<std::thread> threads;
    for (unsigned t = 0; t < std::max(1u, std::thread::hardware_concurrency()); ++t) threads.emplace_back(work);
    for (auto& t : threads) t.join();

    auto grid = openvdb::FloatGrid::create(0.f);
    grid->setName(spec.name);
    grid->setGridClass(openvdb::GRID_FOG_VOLUME);
    auto xform = openvdb::math::Transform::createLinearTransform(spec.voxelSize);
    xform->postTranslate(openvdb::Vec3d(spec.origin.x, spec.origin.y, spec.origin.z));
    grid->setTransform(xform);
    grid->setSaveFloatAsHalf(spec.half);
    auto& tree = grid->tree();
    for (const Block& b : blocks) {
        if (b.values.empty()) continue;
        auto* leaf = tree.touchLeaf(b.origin);
        // LeafNode offsets are x-major: offset = i * 64 + j * 8 + k, matching the block layout above.
        for (uint32_t n = 0; n < 512; ++n)
            if (b.values[n] > 0.f) leaf->setValueOn(n, b.values[n]);
    }
    tree.prune();
    return grid;
}

void writeVdb(const fs::path& path, const std::vector<openvdb::GridBase::Ptr>& grids) {
    openvdb::io::File file(path.string());
    file.setCompression(openvdb::io::COMPRESS_BLOSC | openvdb::io::COMPRESS_ACTIVE_MASK);
    file.write(openvdb::GridCPtrVec(grids.begin(), grids.end()));
    file.close();
    uint64_t voxels = 0;
    for (const auto& g : grids) voxels += g->activeVoxelCount();
    std::printf("  %-24s %10llu active voxels\n", path.filename().c_str(), (unsigned long long)voxels);
}

float smoothstep(float a, float b, float x) {
    float t = std::clamp((x - a) / (b - a), 0.f, 1.f);
    return t * t * (3 - 2 * t);
}

// Distance from a point to a box (0 inside).
float boxDistance(const Bounds3f& b, float3 p) {
    float3 d = max(max(b.pMin - p, p - b.pMax), float3{0, 0, 0});
    return length(d);
}

// ---- the cumulus cloud (same function at every resolution) ----
struct Cloud {
    struct Puff {
        float3 c;
        float r;
    };
    std::vector<Puff> puffs;
    static constexpr float kNoise = 0.16f;
    Cloud() {
        // A flat-bottomed heap of puffs in [-1, 1]^3 (seed 7).
        puffs.push_back({{0.f, -0.1f, 0.f}, 0.5f});
        for (uint32_t i = 0; i < 9; ++i) {
            float a = 2.f * kPi * hashToUnit(7, i, 1), rr = 0.25f + 0.3f * hashToUnit(7, i, 2);
            float r = 0.22f + 0.18f * hashToUnit(7, i, 3);
            puffs.push_back({{rr * std::cos(a), -0.15f + 0.35f * hashToUnit(7, i, 4) * (1 - rr), 0.7f * rr * std::sin(a)}, r});
        }
    }
    float sdf(float3 p) const {
        float d = 1e9f;
        for (const Puff& q : puffs) d = std::min(d, length(p - q.c) - q.r);
        return std::max(d, -0.3f - p.y);  // flat base
    }
    bool mayBeNonZero(const Bounds3f& b) const {
        float d = 1e9f;
        for (const Puff& q : puffs) d = std::min(d, boxDistance(b, q.c) - q.r);
        return d < kNoise + 0.01f && b.pMax.y > -0.31f;
    }
    float density(float3 p) const {
        float s = -sdf(p) + kNoise * fbm(p * 5.f, 5, 7);
        return std::clamp(s * 10.f, 0.f, 1.f);
    }
};

void writeCloud(const fs::path& dir, int res) {
    Cloud cloud;
    GridSpec spec;
    spec.dims = {res, res, res};
    spec.voxelSize = 2.f / float(res);
    spec.origin = float3{-1, -1, -1} + float3{0.5f, 0.5f, 0.5f} * spec.voxelSize;
    spec.half = res > 256;
    auto grid = makeGrid(spec, [&](float3 p) { return cloud.density(p); },
                         [&](const Bounds3f& b) { return cloud.mayBeNonZero(b); });
    writeVdb(dir / ("cloud_" + std::to_string(res) + ".vdb"), {grid});
}

// ---- the smoke plume: a turbulent column rising from the ground, widening with height ----
float plumeDensity(float3 p) {
    const float h = p.y / 4.f;  // 0 at the ground, 1 at the top
    if (h < 0.f || h > 1.f) return 0.f;
    float3 q = p + float3{0.35f * fbm(p * 1.2f, 3, 11), 0.f, 0.35f * fbm(p * 1.2f + float3{31, 0, 7}, 3, 12)} * h;
    const float radius = 0.12f + 0.5f * h;
    const float r = std::sqrt(q.x * q.x + q.z * q.z) / radius;
    const float core = 1.f - smoothstep(0.6f, 1.f, r + 0.25f * fbm(p * 4.f, 4, 13));
    return core * (1.f - smoothstep(0.75f, 1.f, h)) * smoothstep(0.f, 0.05f, h) * (1.2f - 0.7f * h);
}

void writePlume(const fs::path& dir) {
    GridSpec spec;
    spec.dims = {80, 200, 80};
    spec.voxelSize = 0.02f;
    spec.origin = {-0.79f, 0.01f, -0.79f};
    auto grid = makeGrid(spec, plumeDensity, [](const Bounds3f&) { return true; });
    writeVdb(dir / "smoke_plume.vdb", {grid});
}

// ---- the default scene's small fog blob ----
void writeDefault(const fs::path& dir) {
    GridSpec spec;
    spec.dims = {32, 32, 32};
    spec.voxelSize = 1.f / 32.f;
    spec.origin = {-0.5f + 0.5f / 32.f, 0.5f / 32.f, -0.5f + 0.5f / 32.f};
    auto grid = makeGrid(
        spec,
        [](float3 p) {
            float d = length(p - float3{0, 0.5f, 0}) - 0.38f + 0.1f * fbm(p * 6.f, 3, 3);
            return std::clamp(-d * 12.f, 0.f, 1.f);
        },
        [](const Bounds3f&) { return true; });
    writeVdb(dir / "default_fog.vdb", {grid});

    GltfWriter g;
    int ground = g.addMaterial("ground", {0.5f, 0.5f, 0.5f}, 0.9f);
    int box = g.addMaterial("box", {0.7f, 0.3f, 0.2f}, 0.5f);
    g.addQuad({0, 0, 0}, {0, 0, 6}, {6, 0, 0}, ground);  // faces +y
    g.addBox({0.7f, 0.f, -0.4f}, {1.3f, 0.6f, 0.2f}, box);
    g.writeGltf(dir / "default_ground.gltf");
}

// ---- animated ground fog among pillars ----
void writeFogAnimation(const fs::path& dir) {
    for (int frame = 0; frame < 8; ++frame) {
        const float t = float(frame) / 24.f;
        GridSpec spec;
        spec.dims = {120, 16, 120};
        spec.voxelSize = 0.05f;
        spec.origin = {-2.975f, 0.025f, -2.975f};
        auto grid = makeGrid(
            spec,
            [t](float3 p) {
                float3 q = p * 1.5f + float3{2.5f, 0.3f, 0.8f} * t;
                float n = 0.5f + 0.6f * fbm(q, 4, 21);
                return std::clamp(n, 0.f, 1.f) * std::exp(-p.y / 0.25f) * (1.f - smoothstep(2.5f, 3.f, std::max(std::fabs(p.x), std::fabs(p.z))));
            },
            [](const Bounds3f&) { return true; });
        char name[32];
        std::snprintf(name, sizeof(name), "fog_anim_%04d.vdb", frame);
        writeVdb(dir / name, {grid});
    }
    GltfWriter g;
    int ground = g.addMaterial("ground", {0.35f, 0.35f, 0.32f}, 0.95f);
    int stone = g.addMaterial("stone", {0.6f, 0.58f, 0.55f}, 0.7f);
    g.addQuad({0, 0, 0}, {0, 0, 8}, {8, 0, 0}, ground);
    for (int i = 0; i < 6; ++i) {
        float a = 2.f * kPi * float(i) / 6.f;
        float3 c{1.8f * std::cos(a), 0.f, 1.8f * std::sin(a)};
        g.addBox(c - float3{0.15f, 0.f, 0.15f}, c + float3{0.15f, 1.6f + 0.4f * hashToUnit(5, uint32_t(i)), 0.15f}, stone);
    }
    g.writeGltf(dir / "fog_surfaces.gltf");
}

// ---- a street of box buildings with many coloured emissive quads (signs) ----
void writeStreet(const fs::path& dir) {
    GltfWriter g;
    g.rootTranslation = {0, 0, -2};
    int asphalt = g.addMaterial("asphalt", {0.08f, 0.08f, 0.09f}, 0.8f);
    int walk = g.addMaterial("sidewalk", {0.3f, 0.3f, 0.3f}, 0.9f);
    g.addQuad({0, 0, -20}, {0, 0, 44}, {8, 0, 0}, asphalt);
    g.addQuad({-5.5f, 0.01f, -20}, {0, 0, 44}, {3, 0, 0}, walk);
    g.addQuad({5.5f, 0.01f, -20}, {0, 0, 44}, {3, 0, 0}, walk);
    const float3 palette[] = {{1.f, 0.2f, 0.1f}, {0.1f, 0.5f, 1.f}, {0.2f, 1.f, 0.3f}, {1.f, 0.8f, 0.2f},
                              {0.9f, 0.2f, 1.f}, {0.2f, 1.f, 1.f}, {1.f, 0.5f, 0.7f}, {1.f, 1.f, 1.f}};
    std::vector<int> signMaterials;
    for (int c = 0; c < 8; ++c)
        signMaterials.push_back(g.addMaterial("sign" + std::to_string(c), {0.1f, 0.1f, 0.1f}, 0.5f, 0.f, palette[c] * 20.f));
    std::vector<int> walls;
    for (int c = 0; c < 4; ++c)
        walls.push_back(g.addMaterial("wall" + std::to_string(c),
                                      float3{0.35f, 0.32f, 0.3f} + float3{0.2f, 0.15f, 0.1f} * hashToUnit(9, uint32_t(c)), 0.85f));
    uint32_t lightIndex = 0;
    for (int side = -1; side <= 1; side += 2) {
        float z = 0.f;
        for (int b = 0; z > -40.f; ++b) {
            const uint32_t key = uint32_t(b * 2 + (side > 0));
            const float width = 3.f + 2.f * hashToUnit(17, key), height = 4.f + 8.f * hashToUnit(17, key, 1);
            const float x0 = side < 0 ? -11.f : 7.f, x1 = side < 0 ? -7.f : 11.f;
            g.addBox({x0, 0.f, z - width}, {x1, height, z - 0.2f}, walls[key % 4]);
            // Three signs on the facade toward the street (x = -7 or 7), facing the street.
            const float facade = side < 0 ? -6.98f : 6.98f;
            for (int s = 0; s < 3; ++s, ++lightIndex) {
                const float sz = z - width * (0.25f + 0.25f * float(s)), sy = 1.5f + (height - 2.5f) * hashToUnit(19, lightIndex);
                const int m = signMaterials[size_t(hashToUnit(23, lightIndex) * 8.f) % 8];
                // cross(u, v) must point toward the street: +x on the left side, -x on the right.
                float3 u{0, 0, side < 0 ? -0.8f : 0.8f}, v{0, 0.4f, 0};
                g.addQuad({facade, sy, sz}, u, v, m);
            }
            z -= width + 0.4f;
        }
    }
    g.writeGlb(dir / "street.glb");
    std::printf("  %-24s %10u sign quads\n", "street.glb", lightIndex);
}

// ---- a gently varying fog for the Cornell box (unit cube; the scene scales and places it) ----
void writeCornellFog(const fs::path& dir) {
    GridSpec spec;
    spec.dims = {64, 64, 64};
    spec.voxelSize = 1.f / 64.f;
    spec.origin = {0.5f / 64.f, 0.5f / 64.f, 0.5f / 64.f};
    auto grid = makeGrid(spec, [](float3 p) { return std::clamp(0.6f + 0.4f * fbm(p * 3.f, 3, 31), 0.05f, 1.f); },
                         [](const Bounds3f&) { return true; });
    writeVdb(dir / "cornell_fog.vdb", {grid});
}

}  // namespace

int main(int argc, char** argv) {
    try {
        fs::path out;
        std::string only;
        for (int i = 1; i < argc; ++i) {
            std::string a = argv[i];
            if (a == "--out" && i + 1 < argc) out = argv[++i];
            else if (a == "--only" && i + 1 < argc) only = argv[++i];
            else if (a == "--help" || a == "-h") {
                std::printf("usage: ghost-scene-gen --out <dir> [--only default|plume|fog|street|cloud|cornell]\n");
                return 0;
            } else {
                fail("ghost-scene-gen: unknown argument '", a, "' (try --help)");
            }
        }
        if (out.empty()) fail("ghost-scene-gen: --out <dir> is required");
        ensureDirectory(out);
        openvdb::initialize();
        const auto t0 = std::chrono::steady_clock::now();
        auto want = [&](const char* name) { return only.empty() || only == name; };
        std::printf("ghost-scene-gen: writing to %s\n", out.c_str());
        if (want("default")) writeDefault(out);
        if (want("plume")) {
            writePlume(out);
            GltfWriter g;
            g.addQuad({0, 0, 0}, {0, 0, 12}, {12, 0, 0}, g.addMaterial("ground", {0.4f, 0.38f, 0.35f}, 0.9f));
            g.writeGltf(out / "plume_ground.gltf");
        }
        if (want("fog")) writeFogAnimation(out);
        if (want("street")) writeStreet(out);
        if (want("cornell")) writeCornellFog(out);
        if (want("cloud")) {
            writeCloud(out, 128);
            writeCloud(out, 512);
        }
        std::printf("ghost-scene-gen: done in %.1f s\n",
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
}
