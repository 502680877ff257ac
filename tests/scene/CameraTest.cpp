// CameraTest: view/projection conventions (Vulkan clip space, pixel (0,0) top-left), keyframes, previous-frame
// matrices and jitter.
#include <gtest/gtest.h>

#include "scene/Camera.h"

using namespace ghost;

namespace {
CameraDesc desc() {
    CameraDesc d;
    d.position = {1, 2, 5};
    d.target = {0, 1, 0};
    d.fovY = 50;
    return d;
}
float4 clip(const Camera& c, float3 p) { return c.viewProj() * float4{p.x, p.y, p.z, 1}; }
}  // namespace

TEST(Camera, ViewLooksDownMinusZ) {
    Camera c(desc(), 400, 200);
    float3 t = c.view().transformPoint({0, 1, 0});
    EXPECT_NEAR(t.x, 0.f, 1e-5f);
    EXPECT_NEAR(t.y, 0.f, 1e-5f);
    EXPECT_NEAR(t.z, -length(float3{1, 1, 5}), 1e-5f);
    float3 eye = c.view().transformPoint({1, 2, 5});
    EXPECT_NEAR(length(eye), 0.f, 1e-5f);
}

TEST(Camera, ProjectionIsVulkanWithTopLeftPixels) {
    Camera c(desc(), 400, 200);
    // Primary rays through pixels project back onto the same pixels; y grows downward.
    for (float2 px : {float2{0.5f, 0.5f}, float2{399.5f, 10.f}, float2{200.f, 100.f}, float2{37.f, 180.f}}) {
        Ray r = c.primaryRay(px.x, px.y);
        float4 q = clip(c, r.o + r.d * 3.f);
        float ndcX = q.x / q.w, ndcY = q.y / q.w, depth = q.z / q.w;
        EXPECT_NEAR((ndcX * 0.5f + 0.5f) * 400.f, px.x, 1e-2f);
        EXPECT_NEAR((ndcY * 0.5f + 0.5f) * 200.f, px.y, 1e-2f);
        EXPECT_GT(depth, 0.f);
        EXPECT_LT(depth, 1.f);
    }
    // The centre ray is the view direction; a point above the target is in the upper half of the image.
    Ray centre = c.primaryRay(200, 100);
    float3 f = normalize(float3{-1, -1, -5});
    EXPECT_NEAR(dot(centre.d, f), 1.f, 1e-6f);
    float4 up = clip(c, {0, 1.5f, 0});
    EXPECT_LT(up.y / up.w, 0.f);
    // Depth: 0 at the near plane, 1 at the far plane.
    float4 n = clip(c, float3{1, 2, 5} + f * c.nearPlane), fa = clip(c, float3{1, 2, 5} + f * c.farPlane);
    EXPECT_NEAR(n.z / n.w, 0.f, 1e-4f);
    EXPECT_NEAR(fa.z / fa.w, 1.f, 1e-4f);
    // The top edge of the frustum is fovY/2 above the axis.
    Ray top = c.primaryRay(200, 0);
    EXPECT_NEAR(degrees(std::acos(dot(top.d, f))), 25.f, 1e-3f);
}

TEST(Camera, KeyframesInterpolateAndHold) {
    CameraDesc d = desc();
    d.keyframes = {{0.f, {0, 0, 5}, {0, 0, 0}}, {1.f, {5, 0, 0}, {0, 0, 0}}, {3.f, {0, 0, -5}, {0, 1, 0}}};
    Camera c(d, 64, 64);
    EXPECT_TRUE(c.animated());
    EXPECT_EQ(c.stateAt(-1).position, (float3{0, 0, 5}));
    EXPECT_EQ(c.stateAt(0).position, (float3{0, 0, 5}));
    float3 at1 = c.stateAt(1).position;
    EXPECT_NEAR(at1.x, 5.f, 1e-5f);
    EXPECT_NEAR(at1.z, 0.f, 1e-5f);
    EXPECT_EQ(c.stateAt(10).position, (float3{0, 0, -5}));
    EXPECT_EQ(c.stateAt(10).target, (float3{0, 1, 0}));
    // Smooth in between: continuous and away from the straight chord (an orbit bends outward).
    float3 mid = c.stateAt(0.5).position;
    EXPECT_GT(length(mid), length(float3{2.5f, 0, 2.5f}));
    float3 a = c.stateAt(0.999).position, b = c.stateAt(1.001).position;
    EXPECT_LT(length(a - b), 0.05f);
}

TEST(Camera, PreviousFrameMatricesAndJitter) {
    CameraDesc d = desc();
    d.keyframes = {{0.f, {0, 0, 5}, {0, 0, 0}}, {1.f, {5, 0, 0}, {0, 0, 0}}};
    Camera c(d, 64, 64);
    c.update(0.0, 0);
    EXPECT_EQ(c.prevViewProj(), c.viewProj());  // the first frame has no history
    float4x4 first = c.viewProj();
    c.update(0.5, 1);
    EXPECT_EQ(c.prevViewProj(), first);
    EXPECT_FALSE(c.viewProj() == first);
    CameraGpuData g = c.gpuData();
    EXPECT_EQ(g.prevViewProj, first.transposed());
    EXPECT_EQ(g.frameIndex, 1u);
    // Halton (2, 3) jitter, centred.
    EXPECT_NEAR(haltonJitter(0).x, 0.f, 1e-6f);                 // 1/2 - 1/2
    EXPECT_NEAR(haltonJitter(0).y, 1.f / 3.f - 0.5f, 1e-6f);
    EXPECT_NEAR(haltonJitter(1).x, 0.25f - 0.5f, 1e-6f);
    float2 sum{};
    for (uint32_t i = 0; i < 256; ++i) {
        float2 j = haltonJitter(i);
        ASSERT_GE(j.x, -0.5f);
        ASSERT_LT(j.x, 0.5f);
        sum.x += j.x, sum.y += j.y;
    }
    EXPECT_NEAR(sum.x / 256, 0.f, 0.01f);
    EXPECT_NEAR(sum.y / 256, 0.f, 0.01f);
    c.update(0.6, 2, false);
    EXPECT_EQ(c.jitter().x, 0.f);
}
