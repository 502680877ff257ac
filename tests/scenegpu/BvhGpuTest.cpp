// BvhGpuTest: closest hits through the BVH on the GPU (shaders/bvh.glsl) equal CPU brute force on random rays, on
// the shared Cornell box and on generated scenes; any-hit agrees; mirror rays leaving a hit from offsetRayOrigin
// never hit their own triangle.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "SceneGpuTestUtil.h"

using namespace ghost;
using namespace ghost::test;

namespace {

void expectGpuHitsEqualBruteForce(const std::string& sceneName, uint32_t count, uint32_t seed) {
    SCOPED_TRACE(sceneName);
    GpuScene& s = gpuScene(shippedScene(sceneName));
    const TriangleMesh& mesh = s.scene->mesh();
    ASSERT_GT(mesh.triangleCount(), 0u);
    const Bounds3f b = mesh.bounds();
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.f, 1.f);
    std::vector<Ray> rays;
    std::vector<Vec4> packed;
    for (uint32_t i = 0; i < count; ++i) {
        // From around the bounds (and from inside) toward random points inside them; some rays are short.
        float3 target = b.pMin + b.diagonal() * float3{u(rng), u(rng), u(rng)};
        float3 origin = b.centroid() + normalize(float3{u(rng) - 0.5f, u(rng) - 0.5f, u(rng) - 0.5f}) * length(b.diagonal());
        if (i % 3 == 0) origin = b.pMin + b.diagonal() * float3{u(rng), u(rng), u(rng)};
        Ray ray{origin, normalize(target - origin)};
        if (i % 5 == 0) ray.tMax = 0.5f * length(target - origin);
        if (i % 7 == 0) ray.tMin = 0.1f * length(target - origin);
        rays.push_back(ray);
        packed.push_back({ray.o.x, ray.o.y, ray.o.z, ray.tMin});
        packed.push_back({ray.d.x, ray.d.y, ray.d.z, ray.tMax});
    }
    auto k = sceneTestKernel("BvhRays.comp");
    gpu::ShaderVars vars(k);
    vars["gRays"] = toGpu(packed, "rays");
    auto out = outputBuffer(count * 3 * sizeof(Vec4), "hits");
    vars["gHits"] = out;
    vars["pc"]["count"] = count;
    dispatchWithScene(vars, *s.gpu, count);
    auto hits = fromGpu<Vec4>(out, count * 3);

    int refHits = 0, missMismatch = 0, tMismatch = 0, anyMismatch = 0, selfHits = 0, bounces = 0;
    for (uint32_t i = 0; i < count; ++i) {
        const TriangleHit ref = closestHitBruteForce(mesh, rays[i]);
        const Vec4& h = hits[3 * i];
        uint32_t tri;
        std::memcpy(&tri, &h.y, 4);
        refHits += ref.hit();
        const bool gpuHit = tri != ~0u;
        if (gpuHit != ref.hit()) {
            if (++missMismatch < 5) ADD_FAILURE() << "ray " << i << ": GPU " << (gpuHit ? "hit" : "miss") << ", CPU "
                                                  << (ref.hit() ? "hit" : "miss") << " (t " << ref.t << ")";
            continue;
        }
        // Same distance (a different triangle is fine only on a shared edge, where t agrees).
        if (ref.hit() && (std::fabs(h.x - ref.t) > 1e-4f * std::max(1.f, ref.t) || (tri != ref.triangle &&
                          std::fabs(h.x - ref.t) > 1e-6f * std::max(1.f, ref.t)))) {
            if (++tMismatch < 5) ADD_FAILURE() << "ray " << i << ": GPU t " << h.x << " triangle " << tri << ", CPU t "
                                               << ref.t << " triangle " << ref.triangle;
        }
        const Vec4& extra = hits[3 * i + 1];
        if ((extra.x != 0.f) != ref.hit()) ++anyMismatch;
        if (ref.hit()) {
            EXPECT_EQ(uint32_t(extra.y), mesh.materialIds[tri]) << "material of ray " << i;
            EXPECT_LE(extra.z, 0.f) << "geometric normal must face the ray";
            uint32_t tri2;
            std::memcpy(&tri2, &hits[3 * i + 2].y, 4);
            bounces += tri2 != ~0u;
            selfHits += tri2 == tri;
        }
    }
    EXPECT_EQ(missMismatch, 0);
    EXPECT_EQ(tMismatch, 0);
    EXPECT_EQ(anyMismatch, 0) << "any-hit disagrees with the closest hit";
    EXPECT_EQ(selfHits, 0) << "mirror rays hit the triangle they leave";
    EXPECT_GT(refHits, int(count / 10)) << "too few rays hit anything for the test to mean much";
    EXPECT_GT(bounces, 0);
}

}  // namespace

class BvhGpu : public GpuTest {};

TEST_F(BvhGpu, CornellBoxClosestHitsEqualBruteForce) { expectGpuHitsEqualBruteForce("cornell_smoke.json", 3000, 1); }

TEST_F(BvhGpu, GeneratedStreetClosestHitsEqualBruteForce) { expectGpuHitsEqualBruteForce("street.json", 3000, 2); }

TEST_F(BvhGpu, DefaultSceneClosestHitsEqualBruteForce) { expectGpuHitsEqualBruteForce("default.json", 2000, 3); }
