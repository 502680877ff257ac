// CpuTracking: CPU twins of the GPU random streams (shaders/rng.glsl, pathStreams.glsl) and of the tracking
// primitives (shaders/volume/MajorantDDA.glsl, Tracking.glsl) for tests: the same draws, the majorant walked
// exactly in double precision over the cell planes of the MajorantGrid, the density looked up with NanoGrid's own
// trilinear lookup. A GPU result and its twin agree up to float rounding (a decision may flip where a draw lands
// within rounding of a threshold: tests allow a stated small fraction of such rays).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "scene/BVH.h"
#include "scene/Math.h"
#include "scene/Volume.h"

namespace ghost::test {

// ---- shaders/rng.glsl
struct CpuRng {
    uint32_t key[4] = {0, 0, 0, 0};
    uint32_t counter = 0;

    static void pcg4d(uint32_t v[4]) {
        for (int i = 0; i < 4; ++i) v[i] = v[i] * 1664525u + 1013904223u;
        v[0] += v[1] * v[3], v[1] += v[2] * v[0], v[2] += v[0] * v[1], v[3] += v[1] * v[2];
        for (int i = 0; i < 4; ++i) v[i] ^= v[i] >> 16u;
        v[0] += v[1] * v[3], v[1] += v[2] * v[0], v[2] += v[0] * v[1], v[3] += v[1] * v[2];
    }
    // rngCreate(pixel, frame, pathIndex, segment, seed)
    static CpuRng create(uint32_t px, uint32_t py, uint32_t frame, uint32_t pathIndex, uint32_t segment, uint32_t seed) {
        uint32_t v[4] = {px, py, frame, pathIndex};
        pcg4d(v);
        const uint32_t m[4] = {segment, seed, 0x9e3779b9u, 0x85ebca6bu};
        for (int i = 0; i < 4; ++i) v[i] ^= m[i];
        pcg4d(v);
        CpuRng r;
        std::copy(v, v + 4, r.key);
        return r;
    }
    // rngSegment(path, segment)
    CpuRng segment(uint32_t s) const {
        uint32_t v[4] = {key[0] ^ s, key[1] ^ 0x27d4eb2fu, key[2] ^ (s * 0x165667b1u), key[3] ^ 0xc2b2ae35u};
        pcg4d(v);
        CpuRng r;
        std::copy(v, v + 4, r.key);
        return r;
    }
    // Draw n of the stream, as rngNext after rngSkipTo(n): the top 24 bits.
    float at(uint32_t n) const {
        uint32_t v[4] = {key[0], key[1], key[2], key[3] ^ n};
        pcg4d(v);
        return float(v[0] >> 8u) * (1.f / 16777216.f);
    }
    float next() { return at(counter++); }
};

// ---- shaders/volume/MajorantDDA.glsl: the majorant along a world ray, piecewise constant between the ray's
// crossings of the cell planes.
struct CpuMajorant {
    const MajorantGrid* grid;
    float4x4 worldToIndex;
    float densityScale;

    // The pieces [ts[i], ts[i + 1]] of [t0, t1] with their majorants.
    void pieces(const Ray& ray, double t0, double t1, std::vector<double>& ts, std::vector<double>& mu) const {
        ts.assign({t0, t1});
        mu.clear();
        if (!(t1 > t0)) return;
        const MajorantGridHeader& h = grid->header();
        const float4 o4 = worldToIndex * float4{ray.o.x, ray.o.y, ray.o.z, 1.f};
        const float4 d4 = worldToIndex * float4{ray.d.x, ray.d.y, ray.d.z, 0.f};
        const double o[3] = {o4.x, o4.y, o4.z}, d[3] = {d4.x, d4.y, d4.z};
        for (int a = 0; a < 3; ++a) {
            if (d[a] == 0.0) continue;
            for (uint32_t k = 0; k <= h.dims[a]; ++k) {
                double t = (double(h.origin[a]) + double(k) * h.brickSize - o[a]) / d[a];
                if (t > t0 && t < t1) ts.push_back(t);
            }
        }
        std::sort(ts.begin(), ts.end());
        for (size_t i = 0; i + 1 < ts.size(); ++i) {
            const double tm = 0.5 * (ts[i] + ts[i + 1]);
            const float3 p{float(o[0] + tm * d[0]), float(o[1] + tm * d[1]), float(o[2] + tm * d[2])};
            mu.push_back(densityScale * double(grid->lookup(p)));
        }
    }
    // Integral of the majorant over [t0, t1].
    double integral(const Ray& ray, double t0, double t1) const {
        std::vector<double> ts, mu;
        pieces(ray, t0, t1, ts, mu);
        double sum = 0;
        for (size_t i = 0; i < mu.size(); ++i) sum += mu[i] * (ts[i + 1] - ts[i]);
        return sum;
    }
};

// One tentative collision's medium, at a world point.
struct CpuMedium {
    const Volume* volume;
    double sigmaT(const float3& x) const {
        const NanoGrid& g = *volume->frame().density;
        const float4 i = g.worldToIndex() * float4{x.x, x.y, x.z, 1.f};
        return double(volume->gpuParams().densityScale) * double(g.sampleTrilinear({i.x, i.y, i.z}));
    }
    CpuMajorant majorant() const {
        const VolumeFrame& f = volume->frame();
        return CpuMajorant{&*f.majorant, f.density->worldToIndex(), volume->gpuParams().densityScale};
    }
};

// The walk of a tracking loop: tentative collisions at optical depths tau_0, tau_1, ... from the ray start, each
// marched from the previous collision (one depth per collision, never redrawn at cell boundaries).
struct CpuMajorantWalk {
    std::vector<double> ts, mu;
    size_t piece = 0;
    double t = 0;

    CpuMajorantWalk(const CpuMajorant& m, const Ray& ray, double tEnd) {
        m.pieces(ray, ray.tMin, tEnd, ts, mu);
        t = ray.tMin;
    }
    // Advances by tau; false past the end (tau then holds what was left).
    bool advance(double& tau, double& tOut, double& muOut) {
        for (; piece < mu.size(); ++piece) {
            const double dt = ts[piece + 1] - t;
            if (mu[piece] > 0 && mu[piece] * dt >= tau) {
                t += tau / mu[piece];
                tOut = t, muOut = mu[piece], tau = 0;
                return true;
            }
            tau -= mu[piece] * dt;
            t = ts[piece + 1];
        }
        return false;
    }
};

inline double tauOf(float u) { return -std::log(1.0 - double(u)); }

}  // namespace ghost::test
