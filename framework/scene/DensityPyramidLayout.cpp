// DensityPyramidLayout: level sizes, offsets, the budget decision and the GPU table.
#include "scene/DensityPyramidLayout.h"

#include <cstdio>
#include <cstring>

#include "core/Error.h"
#include "scene/NanoGrid.h"

namespace ghost {

namespace {

std::string mib(uint64_t bytes) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.1f MiB", double(bytes) / double(1 << 20));
    return buf;
}

std::string dimsText(int3 d) {
    return std::to_string(d.x) + "x" + std::to_string(d.y) + "x" + std::to_string(d.z);
}

// The levels of one density grid, with no offsets yet.
std::vector<PyramidLevel> levelsOf(const NanoGrid& g, uint32_t count) {
    std::vector<PyramidLevel> out;
    if (g.activeVoxelCount() == 0) return out;
    const int3 lo = pyramidLevel0Min(g), hi = g.indexMax();
    const int3 n0{hi.x - lo.x + 2, hi.y - lo.y + 2, hi.z - lo.z + 2};
    const float4x4& m = g.indexToWorld();
    float3 axisWorld;
    for (int a = 0; a < 3; ++a) axisWorld[a] = length(float3{m.m[0][a], m.m[1][a], m.m[2][a]});
    int3 n = n0;
    for (uint32_t k = 0; k < count; ++k) {
        if (k > 0) {
            if (n.x == 1 && n.y == 1 && n.z == 1) break;
            n = {int(pyramidNextSize(uint32_t(n.x))), int(pyramidNextSize(uint32_t(n.y))),
                 int(pyramidNextSize(uint32_t(n.z)))};
        }
        PyramidLevel l;
        l.dims = n;
        for (int a = 0; a < 3; ++a) {
            l.scale[a] = float(n0[a]) / float(n[a]);
            l.origin[a] = float(lo[a]) - 0.5f + 0.5f * l.scale[a];
        }
        l.voxelWorld = (axisWorld.x * l.scale.x + axisWorld.y * l.scale.y + axisWorld.z * l.scale.z) / 3.f;
        out.push_back(l);
    }
    return out;
}

uint64_t storedVoxels(const PyramidVolume& v, uint32_t denseFrom) {
    uint64_t n = 0;
    for (size_t k = denseFrom; k < v.levels.size(); ++k) n += v.levels[k].voxelCount();
    return n;
}

}  // namespace

int3 pyramidLevel0Min(const NanoGrid& g) {
    const int3 lo = g.indexMin();
    return {lo.x - 1, lo.y - 1, lo.z - 1};
}

uint32_t pyramidNextSize(uint32_t n) {
    return n <= 1 ? 1 : (n % 2 == 0 ? n / 2 : (n - 1) / 2);
}

PyramidLayout planDensityPyramid(const std::vector<PyramidVolumeInput>& inputs, uint32_t levels,
                                 uint64_t maxBindingBytes, const std::string& limitName, const std::string& context) {
    if (levels < 1 || levels > kPyramidMaxLevels)
        fail(context, ": density pyramid: levels must be 1 to ", kPyramidMaxLevels, ", got ", levels);
    PyramidLayout out;
    for (const PyramidVolumeInput& in : inputs) {
        PyramidVolume v;
        v.name = in.name;
        v.animated = in.animated;
        if (in.density) {
            v.indexMin = pyramidLevel0Min(*in.density);
            v.worldToIndex = in.density->worldToIndex();
            v.levels = levelsOf(*in.density, levels);
        }
        out.volumes.push_back(std::move(v));
    }
    const uint64_t tableWords = kPyramidHeaderWords + uint64_t(out.volumes.size()) * kPyramidVolumeWords;
    const uint64_t limitWords = maxBindingBytes / 4;
    auto totals = [&](uint64_t& density, uint64_t& conservative) {
        density = tableWords, conservative = 0;
        for (const PyramidVolume& v : out.volumes) density += storedVoxels(v, v.denseFrom);
        conservative = density - tableWords;
    };
    // Give up dense level 0, largest static volume first, until both buffers fit.
    uint64_t density, conservative;
    for (totals(density, conservative); density > limitWords || conservative > limitWords;
         totals(density, conservative)) {
        PyramidVolume* largest = nullptr;
        for (PyramidVolume& v : out.volumes)
            if (v.denseFrom == 0 && v.levels.size() > 1 && !v.animated &&
                (!largest || v.levels[0].voxelCount() > largest->levels[0].voxelCount()))
                largest = &v;
        if (largest) {
            largest->denseFrom = 1;
            continue;
        }
        // Nothing left to give up: name the biggest consumer.
        const PyramidVolume* worst = nullptr;
        for (const PyramidVolume& v : out.volumes)
            if (!worst || storedVoxels(v, v.denseFrom) > storedVoxels(*worst, worst->denseFrom)) worst = &v;
        const uint64_t bytes = 4 * std::max(density, conservative);
        std::string what = worst->name + " (level 0 " + dimsText(worst->levels[0].dims) + " voxels, levels " +
                           std::to_string(worst->denseFrom) + ".." + std::to_string(worst->levels.size() - 1) +
                           " stored)";
        if (worst->animated && worst->denseFrom == 0)
            fail(context, ": density pyramid: ", what, " needs ", mib(bytes), " in one storage buffer, more than ",
                 limitName, " (", mib(maxBindingBytes),
                 "); an animated volume keeps level 0 dense because temporal "
                 "reuse reads the previous frame's, so use a coarser grid for it");
        fail(context, ": density pyramid: ", what, " needs ", mib(bytes), " in one storage buffer, more than ",
             limitName, " (", mib(maxBindingBytes), "); use a coarser grid or fewer volumes");
    }
    // Offsets: the table heads the density buffer; levels follow volume by volume.
    uint64_t d = tableWords, c = 0;
    for (PyramidVolume& v : out.volumes)
        for (size_t k = 0; k < v.levels.size(); ++k) {
            PyramidLevel& l = v.levels[k];
            l.dense = k >= v.denseFrom;
            if (!l.dense) continue;
            l.densityOffset = d, l.conservativeOffset = c;
            d += l.voxelCount(), c += l.voxelCount();
        }
    out.densityWords = d, out.conservativeWords = c;
    return out;
}

std::vector<uint32_t> PyramidLayout::table() const {
    std::vector<uint32_t> t(kPyramidHeaderWords + volumes.size() * kPyramidVolumeWords, 0u);
    auto f = [](float x) {
        uint32_t u;
        std::memcpy(&u, &x, 4);
        return u;
    };
    t[0] = uint32_t(volumes.size()), t[1] = kPyramidVolumeWords, t[2] = kPyramidMaxLevels;
    for (size_t i = 0; i < volumes.size(); ++i) {
        const PyramidVolume& v = volumes[i];
        uint32_t* w = t.data() + kPyramidHeaderWords + i * kPyramidVolumeWords;
        const float4x4 m = v.worldToIndex.transposed();  // column-major for GLSL
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) w[4 * r + c] = f(m.m[r][c]);
        w[16] = uint32_t(v.levels.size()), w[17] = v.denseFrom;
        for (size_t k = 0; k < v.levels.size(); ++k) {
            const PyramidLevel& l = v.levels[k];
            uint32_t* e = w + 20 + k * kPyramidLevelWords;
            e[0] = f(l.origin.x), e[1] = f(l.origin.y), e[2] = f(l.origin.z), e[3] = uint32_t(l.densityOffset);
            e[4] = f(l.scale.x), e[5] = f(l.scale.y), e[6] = f(l.scale.z), e[7] = uint32_t(l.conservativeOffset);
            e[8] = uint32_t(l.dims.x), e[9] = uint32_t(l.dims.y), e[10] = uint32_t(l.dims.z), e[11] = f(l.voxelWorld);
        }
    }
    return t;
}

}  // namespace ghost
