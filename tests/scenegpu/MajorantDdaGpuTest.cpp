// MajorantDdaGpuTest: the majorant-grid walk on the GPU (shaders/volume/MajorantDDA.glsl) against the CPU integral
// of the majorant along the same rays: the optical depth summed over the DDA's segments equals the integral, and
// majorantAdvance puts a tentative collision where the integral from the ray start reaches the drawn tau (and the
// next one where the integral from there reaches the next tau: one tau per collision, marched across cells).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "CpuTracking.h"
#include "SceneGpuTestUtil.h"

using namespace ghost;
using namespace ghost::test;

namespace {

void expectWalkMatchesIntegral(const std::string& sceneName, uint32_t count, uint32_t seed) {
    SCOPED_TRACE(sceneName);
    GpuScene& s = gpuScene(shippedScene(sceneName));
    const Volume& vol = s.scene->volumes()[0];
    const VolumeFrame& f = vol.frame();
    ASSERT_TRUE(f.majorant && f.density);
    CpuMajorant cpu{&*f.majorant, f.density->worldToIndex(), vol.desc().densityScale};
    // From outside the bounds through a random interior point; some start inside, some end inside.
    const std::vector<Ray> rays = randomRaysThrough(f.worldBounds, count, seed);
    std::mt19937 rng(seed + 1000);
    std::uniform_real_distribution<float> u(0.f, 1.f);
    std::vector<Vec4> packed;
    std::vector<float> tausFlat;
    for (const Ray& ray : rays) {
        packed.push_back({ray.o.x, ray.o.y, ray.o.z, ray.tMin});
        packed.push_back({ray.d.x, ray.d.y, ray.d.z, ray.tMax});
        tausFlat.push_back(-std::log(1.f - u(rng)));
        tausFlat.push_back(-std::log(1.f - u(rng)));
    }
    auto k = sceneTestKernel("MajorantWalk.comp");
    gpu::ShaderVars vars(k);
    vars["gRays"] = toGpu(packed, "rays");
    vars["gTaus"] = toGpu(tausFlat, "taus");
    auto out = outputBuffer(count * sizeof(Vec4), "walk");
    vars["gOut"] = out;
    vars["pc"]["count"] = count;
    vars["pc"]["volume"] = 0u;
    dispatchWithScene(vars, *s.gpu, count);
    auto res = fromGpu<Vec4>(out, count);

    int badTotal = 0, badFirst = 0, badSecond = 0, collided = 0, twice = 0, nonZero = 0, multiCell = 0;
    for (uint32_t i = 0; i < count; ++i) {
        const Ray& r = rays[i];
        const double tEnd = std::isinf(r.tMax) ? 1e30 : r.tMax;
        const double total = cpu.integral(r, r.tMin, tEnd);
        const Vec4& g = res[i];
        nonZero += total > 0;
        multiCell += g.y > 2;
        const double tol = 1e-3 * total + 1e-4;
        if (std::fabs(g.x - total) > tol && ++badTotal < 5)
            ADD_FAILURE() << "ray " << i << ": DDA optical depth " << g.x << " (" << g.y << " segments), CPU integral " << total;
        // First collision: the integral from tMin to tA is tau1 (or the ray escapes with less than tau1).
        const double tau1 = tausFlat[2 * i], tau2 = tausFlat[2 * i + 1];
        if (g.z < 0) {
            if (total > tau1 + 1e-3 * tau1 + 1e-4 && ++badFirst < 5)
                ADD_FAILURE() << "ray " << i << ": escaped although the optical depth " << total << " exceeds tau " << tau1;
            continue;
        }
        ++collided;
        const double at = cpu.integral(r, r.tMin, g.z);
        if (std::fabs(at - tau1) > 2e-3 * tau1 + 1e-3 && ++badFirst < 5)
            ADD_FAILURE() << "ray " << i << ": collision at t " << g.z << " has optical depth " << at << ", tau " << tau1;
        if (g.w < 0) {
            const double rest = cpu.integral(r, g.z, tEnd);
            if (rest > tau2 + 2e-3 * tau2 + 1e-3 && ++badSecond < 5)
                ADD_FAILURE() << "ray " << i << ": second draw escaped with " << rest << " left, tau " << tau2;
            continue;
        }
        ++twice;
        const double between = cpu.integral(r, g.z, g.w);
        if (std::fabs(between - tau2) > 2e-3 * tau2 + 1e-3 && ++badSecond < 5)
            ADD_FAILURE() << "ray " << i << ": second collision " << g.z << " -> " << g.w << " has optical depth " << between
                          << ", tau " << tau2;
    }
    EXPECT_EQ(badTotal, 0);
    EXPECT_EQ(badFirst, 0);
    EXPECT_EQ(badSecond, 0);
    EXPECT_GT(nonZero, int(count / 4)) << "too few rays cross the medium";
    EXPECT_GT(multiCell, int(count / 4)) << "too few rays cross several cells";
    EXPECT_GT(collided, int(count / 10));
    EXPECT_GT(twice, int(count / 20));
}

}  // namespace

class MajorantDdaGpu : public GpuTest {};

TEST_F(MajorantDdaGpu, DisneyCloudWalkIntegratesTheMajorant) { expectWalkMatchesIntegral("cloud.json", 2048, 5); }

TEST_F(MajorantDdaGpu, DefaultFogWalkIntegratesTheMajorant) { expectWalkMatchesIntegral("default.json", 2048, 6); }
