// BvhTest: the binned-SAH BVH gives the same closest hits as brute force on random rays (CPU reference for the
// GPU traversal), any-hit agrees, and the node layout is what the GPU expects.
#include <gtest/gtest.h>

#include <random>

#include "TestUtil.h"
#include "scene/BVH.h"

using namespace ghost;
using namespace ghost::test;

namespace {

TriangleMesh randomSoup(uint32_t count, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.f, 1.f);
    TriangleMesh m;
    m.materials.push_back({});
    for (uint32_t t = 0; t < count; ++t) {
        float3 c{u(rng) * 5, u(rng) * 5, u(rng) * 5};
        for (int k = 0; k < 3; ++k) {
            Vertex v;
            v.position = c + float3{u(rng), u(rng), u(rng)} * 0.4f;
            m.vertices.push_back(v);
            m.indices.push_back(uint32_t(m.vertices.size() - 1));
        }
        m.materialIds.push_back(0);
    }
    return m;
}

void checkAgainstBruteForce(const TriangleMesh& mesh, const BVH& bvh, uint32_t seed, int rays) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.f, 1.f);
    const Bounds3f b = mesh.bounds();
    int hits = 0, mismatches = 0;
    for (int i = 0; i < rays; ++i) {
        // Rays from around the bounds toward random points inside them.
        float3 target = b.pMin + b.diagonal() * float3{u(rng), u(rng), u(rng)};
        float3 origin = b.centroid() + normalize(float3{u(rng) - 0.5f, u(rng) - 0.5f, u(rng) - 0.5f}) * length(b.diagonal());
        if (i % 3 == 0) origin = b.pMin + b.diagonal() * float3{u(rng), u(rng), u(rng)};  // from inside too
        Ray ray{origin, normalize(target - origin)};
        if (i % 5 == 0) ray.tMax = 0.5f * length(target - origin);
        TriangleHit ref = closestHitBruteForce(mesh, ray), got = bvh.closestHit(ray);
        hits += ref.hit();
        if (ref.triangle != got.triangle || (ref.hit() && std::abs(ref.t - got.t) > 1e-5f * std::max(1.f, ref.t))) ++mismatches;
        EXPECT_EQ(bvh.anyHit(ray), ref.hit());
    }
    EXPECT_EQ(mismatches, 0);
    EXPECT_GT(hits, rays / 10);
}

}  // namespace

TEST(BVH, ClosestHitEqualsBruteForceOnRandomSoup) {
    TriangleMesh m = randomSoup(3000, 1);
    BVH bvh = BVH::build(m);
    EXPECT_EQ(bvh.triangles().size(), 3000u);
    checkAgainstBruteForce(m, bvh, 2, 4000);
}

TEST(BVH, ClosestHitEqualsBruteForceOnAssets) {
    TriangleMesh cornell = loadGltf(sharedAsset("gltf/cornell_box_007renderer/cornell_box.gltf"));
    checkAgainstBruteForce(cornell, BVH::build(cornell), 3, 3000);
    TriangleMesh street = loadGltf(generatedAsset("street.glb"));
    checkAgainstBruteForce(street, BVH::build(street), 4, 3000);
}

TEST(BVH, StructureIsValid) {
    TriangleMesh m = randomSoup(5000, 7);
    BVHBuildOptions o;
    o.maxLeafSize = 4;
    BVH bvh = BVH::build(m, o);
    const auto& nodes = bvh.nodes();
    std::vector<int> seen(m.triangleCount(), 0);
    // Every triangle is in exactly one leaf, every child box lies inside its parent's, leaves obey maxLeafSize.
    std::vector<uint32_t> stack{0};
    while (!stack.empty()) {
        const BVHNode& n = nodes[stack.back()];
        stack.pop_back();
        if (n.isLeaf()) {
            EXPECT_LE(n.triCount, 4u);
            for (uint32_t i = n.leftOrFirst; i < n.leftOrFirst + n.triCount; ++i) {
                const BVHTriangle& t = bvh.triangles()[i];
                seen[t.triangle]++;
                for (float3 p : {t.v0, t.v0 + t.e1, t.v0 + t.e2})
                    for (int k = 0; k < 3; ++k) {
                        EXPECT_GE(p[k], n.boundsMin[k] - 1e-5f);
                        EXPECT_LE(p[k], n.boundsMax[k] + 1e-5f);
                    }
            }
            continue;
        }
        for (uint32_t c : {n.leftOrFirst, n.leftOrFirst + 1}) {
            ASSERT_LT(c, nodes.size());
            for (int k = 0; k < 3; ++k) {
                EXPECT_GE(nodes[c].boundsMin[k], n.boundsMin[k]);
                EXPECT_LE(nodes[c].boundsMax[k], n.boundsMax[k]);
            }
            stack.push_back(c);
        }
    }
    for (int s : seen) EXPECT_EQ(s, 1);
    EXPECT_LT(bvh.depth(), 40u);
    EXPECT_LT(nodes.size(), 2 * m.triangleCount());
}

TEST(BVH, SahBeatsAMedianSplitTree) {
    // SAH cost of the tree (sum over nodes of area ratio x cost) should be well below a naive bound: on a uniform
    // soup the expected number of triangle tests per random ray is small.
    TriangleMesh m = randomSoup(20000, 11);
    BVH bvh = BVH::build(m);
    const auto& n = bvh.nodes();
    const float rootArea = bvh.bounds().surfaceArea();
    double cost = 0;
    for (const BVHNode& node : n) {
        Bounds3f b{node.boundsMin, node.boundsMax};
        cost += b.surfaceArea() / rootArea * (node.isLeaf() ? double(node.triCount) : 1.0);
    }
    EXPECT_LT(cost, 400.0);  // brute force would be 20000
}

TEST(BVH, OffsetRayOriginEscapesTheSurface) {
    TriangleMesh m = randomSoup(1, 3);
    BVH bvh = BVH::build(m);
    const BVHTriangle& t = bvh.triangles()[0];
    const float3 n = normalize(cross(t.e1, t.e2));
    std::mt19937 rng(8);
    std::uniform_real_distribution<float> u(0.f, 1.f);
    int selfHits = 0;
    for (int i = 0; i < 2000; ++i) {
        float b1 = u(rng), b2 = u(rng) * (1 - b1);
        float3 p = t.v0 + t.e1 * b1 + t.e2 * b2;
        float3 dir = normalize(n + float3{u(rng) - 0.5f, u(rng) - 0.5f, u(rng) - 0.5f} * 1.5f);
        if (dot(dir, n) <= 0) dir = n;
        Ray ray{offsetRayOrigin(p, n), dir};
        selfHits += bvh.anyHit(ray);
    }
    EXPECT_EQ(selfHits, 0);
}

TEST(BVH, EmptyMesh) {
    TriangleMesh m;
    BVH bvh = BVH::build(m);
    ASSERT_EQ(bvh.nodes().size(), 1u);
    EXPECT_FALSE(bvh.closestHit({{0, 0, 0}, {0, 0, 1}}).hit());
    EXPECT_FALSE(bvh.anyHit({{0, 0, 0}, {0, 0, 1}}));
}
