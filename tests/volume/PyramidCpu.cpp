// PyramidCpu: CPU pyramid and ray integrals for the volume tests.
#include "PyramidCpu.h"

#include <algorithm>
#include <cmath>

namespace ghost::test {

namespace {

size_t at(int3 d, int3 c) {
    return size_t(c.x) + size_t(d.x) * (size_t(c.y) + size_t(d.y) * size_t(c.z));
}
bool inside(int3 d, int3 c) {
    return c.x >= 0 && c.y >= 0 && c.z >= 0 && c.x < d.x && c.y < d.y && c.z < d.z;
}

// Next level size along an axis, and voxel i's finer voxels with their weights.
int nextSize(int n) {
    return n == 1 ? 1 : n / 2;
}
int taps(int nFine, int n, int i, int& first, float w[3]) {
    if (nFine == n) {
        first = i, w[0] = 1.f;
        return 1;
    }
    first = 2 * i;
    if (nFine % 2 == 0) {
        w[0] = w[1] = 0.5f;
        return 2;
    }
    const float s = 1.f / float(2 * n + 1);
    w[0] = float(n - i) * s, w[1] = float(n) * s, w[2] = float(i + 1) * s;
    return 3;
}

// Cell-plane crossings of the ray in level lattice coordinates q = u + shift over [t0, t1], sorted.
std::vector<double> crossings(const CpuPyramid& p, int level, const Ray& ray, double shift, double t0, double t1) {
    double a[3], b[3];
    p.toLevel(level, ray, 0.0, a);
    p.toLevel(level, ray, 1.0, b);
    std::vector<double> ts{t0, t1};
    for (int k = 0; k < 3; ++k) {
        const double q0 = a[k] + shift, dq = b[k] - a[k];
        if (dq == 0.0) continue;
        const double lo = std::floor(std::min(q0 + t0 * dq, q0 + t1 * dq)),
                     hi = std::ceil(std::max(q0 + t0 * dq, q0 + t1 * dq));
        for (double plane = lo; plane <= hi; plane += 1.0) {
            const double t = (plane - q0) / dq;
            if (t > t0 && t < t1) ts.push_back(t);
        }
    }
    std::sort(ts.begin(), ts.end());
    return ts;
}

// The crossings bounding the pieces of [t0, t1] inside a level's box of voxels (nearest) or dual cells (trilinear).
std::vector<double> piecesInBox(const CpuPyramid& p, int level, bool trilinear, const Ray& ray, double t0, double t1) {
    double c0, c1;
    if (!cpuClip(p, level, trilinear, ray, c0, c1)) return {};
    t0 = std::max(t0, c0), t1 = std::min(t1, c1);
    if (!(t1 > t0)) return {};
    return crossings(p, level, ray, trilinear ? 0.0 : 0.5, t0, t1);
}

}  // namespace

float CpuLevel::value(bool c, int3 v) const {
    if (!inside(dims, v)) return 0.f;
    return (c ? conservative : density)[at(dims, v)];
}

double CpuLevel::trilinear(bool c, const double u[3]) const {
    const int3 b{int(std::floor(u[0])), int(std::floor(u[1])), int(std::floor(u[2]))};
    const double f[3] = {u[0] - b.x, u[1] - b.y, u[2] - b.z};
    double sum = 0;
    for (int k = 0; k < 8; ++k) {
        const int dx = k & 1, dy = (k >> 1) & 1, dz = k >> 2;
        const double w = (dx ? f[0] : 1 - f[0]) * (dy ? f[1] : 1 - f[1]) * (dz ? f[2] : 1 - f[2]);
        sum += w * double(value(c, {b.x + dx, b.y + dy, b.z + dz}));
    }
    return sum;
}

void CpuPyramid::toLevel(int level, const Ray& ray, double t, double u[3]) const {
    const CpuLevel& l = levels[size_t(level)];
    const double w[3] = {ray.o.x + t * ray.d.x, ray.o.y + t * ray.d.y, ray.o.z + t * ray.d.z};
    for (int r = 0; r < 3; ++r) {
        double idx = worldToIndex.m[r][3];
        for (int c = 0; c < 3; ++c) idx += double(worldToIndex.m[r][c]) * w[c];
        u[r] = (idx - l.origin[r]) / l.scale[r];
    }
}

double CpuPyramid::voxelWorld(int level) const {
    const CpuLevel& l = levels[size_t(level)];
    return (axisWorld.x * l.scale.x + axisWorld.y * l.scale.y + axisWorld.z * l.scale.z) / 3.0;
}

CpuPyramid cpuPyramid(const NanoGrid& g, float densityScale, uint32_t count) {
    CpuPyramid p;
    p.worldToIndex = g.worldToIndex();
    p.densityScale = densityScale;
    const float4x4& m = g.indexToWorld();
    for (int a = 0; a < 3; ++a)
        p.axisWorld[a] = std::sqrt(m.m[0][a] * m.m[0][a] + m.m[1][a] * m.m[1][a] + m.m[2][a] * m.m[2][a]);
    // Level 0: the active box and one voxel around it.
    const int3 lo{g.indexMin().x - 1, g.indexMin().y - 1, g.indexMin().z - 1}, hi = g.indexMax();
    CpuLevel l0;
    l0.dims = {hi.x - lo.x + 2, hi.y - lo.y + 2, hi.z - lo.z + 2};
    l0.scale = {1, 1, 1};
    l0.origin = {float(lo.x), float(lo.y), float(lo.z)};
    const size_t n0 = size_t(l0.dims.x) * size_t(l0.dims.y) * size_t(l0.dims.z);
    l0.density.resize(n0);
    l0.conservative.resize(n0);
    for (int z = 0; z < l0.dims.z; ++z)
        for (int y = 0; y < l0.dims.y; ++y)
            for (int x = 0; x < l0.dims.x; ++x)
                l0.density[at(l0.dims, {x, y, z})] = std::max(g.value({lo.x + x, lo.y + y, lo.z + z}), 0.f);
    // Conservative level 0: a zero voxel gets the sum of its 3x3x3 neighbourhood (inside the box) / 27, summed as
    // the kernel does: the 3x3 slabs at z - 1, z, z + 1, each y outer, x inner.
    for (int z = 0; z < l0.dims.z; ++z)
        for (int y = 0; y < l0.dims.y; ++y)
            for (int x = 0; x < l0.dims.x; ++x) {
                float d = l0.density[at(l0.dims, {x, y, z})];
                if (d == 0.f) {
                    float sum = 0.f;
                    for (int dz = -1; dz <= 1; ++dz) {
                        float slab = 0.f;
                        for (int dy = -1; dy <= 1; ++dy)
                            for (int dx = -1; dx <= 1; ++dx) slab += l0.value(false, {x + dx, y + dy, z + dz});
                        sum += slab;
                    }
                    d = sum * (1.f / 27.f);
                }
                l0.conservative[at(l0.dims, {x, y, z})] = d;
            }
    p.levels.push_back(std::move(l0));
    while (p.levels.size() < count) {
        const CpuLevel& f = p.levels.back();
        if (f.dims.x == 1 && f.dims.y == 1 && f.dims.z == 1) break;
        CpuLevel l;
        l.dims = {nextSize(f.dims.x), nextSize(f.dims.y), nextSize(f.dims.z)};
        const int3 d0 = p.levels[0].dims;
        for (int a = 0; a < 3; ++a) {
            l.scale[a] = float(d0[a]) / float(l.dims[a]);
            l.origin[a] = float(lo[a]) - 0.5f + 0.5f * l.scale[a];
        }
        const size_t n = size_t(l.dims.x) * size_t(l.dims.y) * size_t(l.dims.z);
        l.density.resize(n);
        l.conservative.resize(n);
        for (int z = 0; z < l.dims.z; ++z)
            for (int y = 0; y < l.dims.y; ++y)
                for (int x = 0; x < l.dims.x; ++x) {
                    int fx, fy, fz;
                    float wx[3], wy[3], wz[3];
                    const int cx = taps(f.dims.x, l.dims.x, x, fx, wx), cy = taps(f.dims.y, l.dims.y, y, fy, wy),
                              cz = taps(f.dims.z, l.dims.z, z, fz, wz);
                    float d = 0.f, c = 0.f;
                    for (int k = 0; k < cz; ++k)
                        for (int j = 0; j < cy; ++j)
                            for (int i = 0; i < cx; ++i) {
                                const float w = wx[i] * wy[j] * wz[k];
                                d += f.value(false, {fx + i, fy + j, fz + k}) * w;
                                c += f.value(true, {fx + i, fy + j, fz + k}) * w;
                            }
                    l.density[at(l.dims, {x, y, z})] = d;
                    l.conservative[at(l.dims, {x, y, z})] = c;
                }
        p.levels.push_back(std::move(l));
    }
    return p;
}

bool cpuClip(const CpuPyramid& p, int level, bool trilinear, const Ray& ray, double& t0, double& t1) {
    double a[3], b[3];
    p.toLevel(level, ray, 0.0, a);
    p.toLevel(level, ray, 1.0, b);
    const int3 d = p.levels[size_t(level)].dims;
    t0 = ray.tMin, t1 = ray.tMax;
    for (int k = 0; k < 3; ++k) {
        // Voxels cover u in [-0.5, dims - 0.5); trilinear lookups are non-zero for u in (-1, dims).
        const double lo = trilinear ? -1.0 : -0.5, hi = trilinear ? double(d[k]) : double(d[k]) - 0.5;
        const double dq = b[k] - a[k];
        if (dq == 0.0) {
            if (a[k] < lo || a[k] > hi) return false;
            continue;
        }
        double ta = (lo - a[k]) / dq, tb = (hi - a[k]) / dq;
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta), t1 = std::min(t1, tb);
    }
    return t0 < t1;
}

double cpuDepthNearest(const CpuPyramid& p, int level, bool c, const Ray& ray, double t0, double t1) {
    const std::vector<double> ts = piecesInBox(p, level, false, ray, t0, t1);
    double sum = 0;
    for (size_t i = 0; i + 1 < ts.size(); ++i) {
        const double tm = 0.5 * (ts[i] + ts[i + 1]);
        sum += cpuSigmaNearest(p, level, c, ray, tm) * (ts[i + 1] - ts[i]);
    }
    return sum;
}

double cpuSigmaNearest(const CpuPyramid& p, int level, bool c, const Ray& ray, double t) {
    double u[3];
    p.toLevel(level, ray, t, u);
    const int3 v{int(std::floor(u[0] + 0.5)), int(std::floor(u[1] + 0.5)), int(std::floor(u[2] + 0.5))};
    return p.densityScale * double(p.levels[size_t(level)].value(c, v));
}

double cpuDepthTrilinear(const CpuPyramid& p, int level, bool c, const Ray& ray, double t0, double t1) {
    const std::vector<double> ts = piecesInBox(p, level, true, ray, t0, t1);
    const double x[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, w[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
    double sum = 0;
    for (size_t i = 0; i + 1 < ts.size(); ++i) {
        const double h = 0.5 * (ts[i + 1] - ts[i]), m = 0.5 * (ts[i + 1] + ts[i]);
        for (int k = 0; k < 3; ++k) {
            double u[3];
            p.toLevel(level, ray, m + h * x[k], u);
            sum += w[k] * h * p.levels[size_t(level)].trilinear(c, u);
        }
    }
    return p.densityScale * sum;
}

double cpuMarchDepth(const CpuPyramid& p, int level, bool c, const Ray& ray, double stepVoxels) {
    double t0, t1;
    if (!cpuClip(p, level, true, ray, t0, t1)) return 0.0;
    const double dt = stepVoxels * p.voxelWorld(level) / length(ray.d);
    const double n = std::ceil((t1 - t0) / dt);
    double sum = 0;
    for (double i = 0; i < n; i += 1.0) {
        const double a = t0 + i * dt, b = std::min(a + dt, t1);
        double u[3];
        p.toLevel(level, ray, 0.5 * (a + b), u);
        sum += p.levels[size_t(level)].trilinear(c, u) * (b - a);
    }
    return p.densityScale * sum;
}

}  // namespace ghost::test
