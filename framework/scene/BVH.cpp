// BVH: binned SAH build and stack traversal.
#include "scene/BVH.h"

#include <algorithm>
#include <cstring>

#include "core/Error.h"

namespace ghost {

float intersectTriangle(const Ray& ray, float3 v0, float3 e1, float3 e2, float& b1, float& b2) {
    const float3 pvec = cross(ray.d, e2);
    const float det = dot(e1, pvec);
    if (det == 0.f) return kInf;
    const float invDet = 1.f / det;
    const float3 tvec = ray.o - v0;
    const float u = dot(tvec, pvec) * invDet;
    if (u < 0.f || u > 1.f) return kInf;
    const float3 qvec = cross(tvec, e1);
    const float v = dot(ray.d, qvec) * invDet;
    if (v < 0.f || u + v > 1.f) return kInf;
    const float t = dot(e2, qvec) * invDet;
    if (!(t > ray.tMin && t < ray.tMax)) return kInf;
    b1 = u, b2 = v;
    return t;
}

float3 offsetRayOrigin(float3 p, float3 n) {
    constexpr float kOrigin = 1.f / 32.f, kFloatScale = 1.f / 65536.f, kIntScale = 256.f;
    float3 r;
    for (int a = 0; a < 3; ++a) {
        const int32_t offset = int32_t(kIntScale * n[a]);
        int32_t bits;
        std::memcpy(&bits, &p[a], 4);
        bits += p[a] < 0 ? -offset : offset;
        float moved;
        std::memcpy(&moved, &bits, 4);
        r[a] = std::fabs(p[a]) < kOrigin ? p[a] + kFloatScale * n[a] : moved;
    }
    return r;
}

namespace {

struct BuildPrim {
    Bounds3f bounds;
    float3 centroid;
    uint32_t triangle;
};

struct Bin {
    Bounds3f bounds;
    uint32_t count = 0;
};

// Past this depth splits are median splits, so depth <= kMedianDepth + log2(triangles) < 64 (the stack size).
constexpr uint32_t kMedianDepth = 32;

struct Builder {
    const BVHBuildOptions& opt;
    std::vector<BuildPrim> prims;
    std::vector<BVHNode> nodes;
    uint32_t depth = 0;

    void setBounds(BVHNode& node, uint32_t first, uint32_t count) {
        Bounds3f b;
        for (uint32_t i = first; i < first + count; ++i) b.expand(prims[i].bounds);
        node.boundsMin = b.pMin, node.boundsMax = b.pMax;
    }

    // Finds the best binned SAH split of prims[first, first+count); false when no split beats a leaf.
    bool findSplit(uint32_t first, uint32_t count, const Bounds3f& nodeBounds, int& bestAxis, float& bestPos,
                   float& bestCost) {
        Bounds3f cb;
        for (uint32_t i = first; i < first + count; ++i) cb.expand(prims[i].centroid);
        bestCost = kInf;
        const uint32_t B = opt.binCount;
        for (int axis = 0; axis < 3; ++axis) {
            const float lo = cb.pMin[axis], hi = cb.pMax[axis];
            if (!(hi > lo)) continue;
            std::vector<Bin> bins(B);
            const float scale = float(B) / (hi - lo);
            for (uint32_t i = first; i < first + count; ++i) {
                uint32_t b = std::min(B - 1, uint32_t((prims[i].centroid[axis] - lo) * scale));
                bins[b].count++;
                bins[b].bounds.expand(prims[i].bounds);
            }
            // Sweep from both sides for the areas and counts left and right of each plane.
            std::vector<float> leftArea(B - 1), rightArea(B - 1);
            std::vector<uint32_t> leftCount(B - 1), rightCount(B - 1);
            Bounds3f lb, rb;
            uint32_t lc = 0, rc = 0;
            for (uint32_t i = 0; i < B - 1; ++i) {
                lb.expand(bins[i].bounds), lc += bins[i].count;
                leftArea[i] = lb.surfaceArea(), leftCount[i] = lc;
                rb.expand(bins[B - 1 - i].bounds), rc += bins[B - 1 - i].count;
                rightArea[B - 2 - i] = rb.surfaceArea(), rightCount[B - 2 - i] = rc;
            }
            for (uint32_t i = 0; i < B - 1; ++i) {
                if (leftCount[i] == 0 || rightCount[i] == 0) continue;
                const float cost = leftArea[i] * float(leftCount[i]) + rightArea[i] * float(rightCount[i]);
                if (cost < bestCost) bestCost = cost, bestAxis = axis, bestPos = lo + float(i + 1) / scale;
            }
        }
        const float area = nodeBounds.surfaceArea();
        bestCost = opt.traversalCost + (area > 0 ? bestCost / area : bestCost);
        return bestCost < kInf;
    }

    void build() {
        struct Task {
            uint32_t node, depth;
        };
        std::vector<Task> stack{{0, 1}};
        while (!stack.empty()) {
            Task task = stack.back();
            stack.pop_back();
            depth = std::max(depth, task.depth);
            const uint32_t first = nodes[task.node].leftOrFirst, count = nodes[task.node].triCount;
            const Bounds3f nodeBounds{nodes[task.node].boundsMin, nodes[task.node].boundsMax};
            if (count <= 1) continue;

            int axis = -1;
            float pos = 0, cost = kInf;
            bool found = findSplit(first, count, nodeBounds, axis, pos, cost);
            // Make a leaf when SAH prefers it and the leaf is small enough.
            if ((!found || cost >= float(count)) && count <= opt.maxLeafSize) continue;

            uint32_t mid;
            if (task.depth >= kMedianDepth) {
                // Deep (unbalanced) trees: median split on the widest axis bounds the depth for the GPU stack.
                Bounds3f cb;
                for (uint32_t i = first; i < first + count; ++i) cb.expand(prims[i].centroid);
                const int a = cb.maxExtentAxis();
                mid = first + count / 2;
                std::nth_element(prims.begin() + first, prims.begin() + mid, prims.begin() + first + count,
                                 [a](const BuildPrim& x, const BuildPrim& y) { return x.centroid[a] < y.centroid[a]; });
            } else if (found) {
                auto it = std::partition(prims.begin() + first, prims.begin() + first + count,
                                         [&](const BuildPrim& p) { return p.centroid[axis] < pos; });
                mid = uint32_t(it - prims.begin());
            } else {
                mid = first;  // all centroids coincide
            }
            if (mid == first || mid == first + count) mid = first + count / 2;  // fall back to an even split

            const uint32_t left = uint32_t(nodes.size());
            nodes.emplace_back();
            nodes.emplace_back();
            nodes[left].leftOrFirst = first, nodes[left].triCount = mid - first;
            nodes[left + 1].leftOrFirst = mid, nodes[left + 1].triCount = first + count - mid;
            setBounds(nodes[left], first, mid - first);
            setBounds(nodes[left + 1], mid, first + count - mid);
            nodes[task.node].leftOrFirst = left, nodes[task.node].triCount = 0;
            stack.push_back({left + 1, task.depth + 1});
            stack.push_back({left, task.depth + 1});
        }
    }
};

// Slab test; returns the entry distance or kInf.
float intersectBounds(const float3& bmin, const float3& bmax, const Ray& ray, const float3& invD) {
    float t0 = ray.tMin, t1 = ray.tMax;
    for (int a = 0; a < 3; ++a) {
        float tn = (bmin[a] - ray.o[a]) * invD[a], tf = (bmax[a] - ray.o[a]) * invD[a];
        if (tn > tf) std::swap(tn, tf);
        t0 = tn > t0 ? tn : t0;  // NaN-safe (0 * inf) keeps the previous bound
        t1 = tf < t1 ? tf : t1;
        if (t0 > t1) return kInf;
    }
    return t0;
}

}  // namespace

BVH BVH::build(const TriangleMesh& mesh, const BVHBuildOptions& options) {
    GHOST_ASSERT(options.binCount >= 2 && options.maxLeafSize >= 1, "bad BVH options");
    Builder b{options, {}, {}, 0};
    const size_t n = mesh.triangleCount();
    b.prims.reserve(n);
    for (uint32_t t = 0; t < n; ++t) {
        BuildPrim p;
        for (int c = 0; c < 3; ++c) p.bounds.expand(mesh.position(t, c));
        p.centroid = p.bounds.centroid();
        p.triangle = t;
        b.prims.push_back(p);
    }
    b.nodes.reserve(2 * n + 1);
    b.nodes.emplace_back();
    b.nodes[0].leftOrFirst = 0, b.nodes[0].triCount = uint32_t(n);
    if (n == 0) {
        b.nodes[0].boundsMin = {1, 1, 1}, b.nodes[0].boundsMax = {0, 0, 0};  // inverted: no ray enters
    } else {
        b.setBounds(b.nodes[0], 0, uint32_t(n));
        b.build();
    }

    BVH bvh;
    bvh.mNodes = std::move(b.nodes);
    bvh.mDepth = b.depth;
    bvh.mTriangles.reserve(n);
    for (const BuildPrim& p : b.prims) {
        BVHTriangle t;
        t.v0 = mesh.position(p.triangle, 0);
        t.e1 = mesh.position(p.triangle, 1) - t.v0;
        t.e2 = mesh.position(p.triangle, 2) - t.v0;
        t.triangle = p.triangle;
        bvh.mTriangles.push_back(t);
    }
    return bvh;
}

Bounds3f BVH::bounds() const {
    if (mTriangles.empty()) return {};
    return {mNodes[0].boundsMin, mNodes[0].boundsMax};
}

TriangleHit BVH::closestHit(const Ray& rayIn) const {
    TriangleHit hit;
    if (mTriangles.empty()) return hit;
    Ray ray = rayIn;
    const float3 invD{1.f / ray.d.x, 1.f / ray.d.y, 1.f / ray.d.z};
    uint32_t stack[64];
    int sp = 0;
    if (intersectBounds(mNodes[0].boundsMin, mNodes[0].boundsMax, ray, invD) == kInf) return hit;
    stack[sp++] = 0;
    while (sp > 0) {
        const BVHNode& node = mNodes[stack[--sp]];
        if (node.isLeaf()) {
            for (uint32_t i = node.leftOrFirst; i < node.leftOrFirst + node.triCount; ++i) {
                const BVHTriangle& tri = mTriangles[i];
                float b1, b2;
                float t = intersectTriangle(ray, tri.v0, tri.e1, tri.e2, b1, b2);
                if (t < ray.tMax) ray.tMax = t, hit = {t, tri.triangle, b1, b2};
            }
            continue;
        }
        // Visit the nearer child first (pushed last).
        uint32_t a = node.leftOrFirst, c = node.leftOrFirst + 1;
        float ta = intersectBounds(mNodes[a].boundsMin, mNodes[a].boundsMax, ray, invD);
        float tc = intersectBounds(mNodes[c].boundsMin, mNodes[c].boundsMax, ray, invD);
        if (ta > tc) std::swap(a, c), std::swap(ta, tc);
        GHOST_ASSERT(sp + 2 <= 64, "BVH traversal stack overflow");
        if (tc != kInf) stack[sp++] = c;
        if (ta != kInf) stack[sp++] = a;
    }
    return hit;
}

bool BVH::anyHit(const Ray& ray) const {
    if (mTriangles.empty()) return false;
    const float3 invD{1.f / ray.d.x, 1.f / ray.d.y, 1.f / ray.d.z};
    uint32_t stack[64];
    int sp = 0;
    stack[sp++] = 0;
    while (sp > 0) {
        const BVHNode& node = mNodes[stack[--sp]];
        if (intersectBounds(node.boundsMin, node.boundsMax, ray, invD) == kInf) continue;
        if (node.isLeaf()) {
            for (uint32_t i = node.leftOrFirst; i < node.leftOrFirst + node.triCount; ++i) {
                float b1, b2;
                if (intersectTriangle(ray, mTriangles[i].v0, mTriangles[i].e1, mTriangles[i].e2, b1, b2) != kInf) return true;
            }
            continue;
        }
        GHOST_ASSERT(sp + 2 <= 64, "BVH traversal stack overflow");
        stack[sp++] = node.leftOrFirst + 1;
        stack[sp++] = node.leftOrFirst;
    }
    return false;
}

TriangleHit closestHitBruteForce(const TriangleMesh& mesh, const Ray& rayIn) {
    TriangleHit hit;
    Ray ray = rayIn;
    for (uint32_t t = 0; t < mesh.triangleCount(); ++t) {
        const float3 v0 = mesh.position(t, 0);
        float b1, b2;
        float d = intersectTriangle(ray, v0, mesh.position(t, 1) - v0, mesh.position(t, 2) - v0, b1, b2);
        if (d < ray.tMax) ray.tMax = d, hit = {d, t, b1, b2};
    }
    return hit;
}

}  // namespace ghost
