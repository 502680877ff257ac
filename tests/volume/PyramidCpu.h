// PyramidCpu: the CPU twin of the Baseline's volume primitives, written from the rules in docs/baseline-notes.md
// without the library's code: the density pyramid (level 0 = the active box grown by one voxel; level sizes,
// averaging weights and the conservative fill in the kernels' order, so the levels match bit for bit) and
// double-precision references along a world ray: the optical depth of a level's nearest density (pieces between
// cell-plane crossings), of its trilinear density (3-point Gauss-Legendre per dual-cell piece, exact for the cubic),
// and the fixed-step midpoint march.
#pragma once

#include <cstdint>
#include <vector>

#include "scene/BVH.h"
#include "scene/Math.h"
#include "scene/NanoGrid.h"

namespace ghost::test {

struct CpuLevel {
    int3 dims;
    float3 origin, scale;  // index = origin + u * scale
    std::vector<float> density, conservative;
    // Voxel c of a copy (0 outside the box).
    float value(bool conservativeCopy, int3 c) const;
    double trilinear(bool conservativeCopy, const double u[3]) const;
};

struct CpuPyramid {
    std::vector<CpuLevel> levels;
    float4x4 worldToIndex;
    float3 axisWorld;  // world length of a level-0 voxel edge per axis
    float densityScale = 1;
    // Level coordinates (voxel centres at integers) of the world ray's point at t.
    void toLevel(int level, const Ray& ray, double t, double u[3]) const;
    double voxelWorld(int level) const;
};

CpuPyramid cpuPyramid(const NanoGrid& grid, float densityScale, uint32_t levels);

// Optical depths over [t0, t1] of a world ray (densityScale included).
double cpuDepthNearest(const CpuPyramid& p, int level, bool conservativeCopy, const Ray& ray, double t0, double t1);
double cpuDepthTrilinear(const CpuPyramid& p, int level, bool conservativeCopy, const Ray& ray, double t0, double t1);
// The march T~ uses: steps of stepVoxels voxels from where the ray enters the level's trilinear box (or tMin),
// the last one shortened to the ray's end; returns the optical depth.
double cpuMarchDepth(const CpuPyramid& p, int level, bool conservativeCopy, const Ray& ray, double stepVoxels);
// The ray's interval inside a level's box of voxels (nearest) or dual cells (trilinear), within [tMin, tMax].
bool cpuClip(const CpuPyramid& p, int level, bool trilinear, const Ray& ray, double& t0, double& t1);
// sigma_t of the nearest density at the ray's point t.
double cpuSigmaNearest(const CpuPyramid& p, int level, bool conservativeCopy, const Ray& ray, double t);

}  // namespace ghost::test
