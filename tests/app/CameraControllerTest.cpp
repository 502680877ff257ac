// CameraController: orbit keeps the distance to the target, look keeps the position, dolly and fly move as
// asked, and pitch never flips over the poles.
#include <gtest/gtest.h>

#include <cmath>

#include "editor/CameraController.h"

using namespace ghost::editor;

namespace {

float distance(const std::array<float, 3>& a, const std::array<float, 3>& b) {
    const float dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    return std::sqrt(dx * dx + dy * dy + dz * dz);
}

CameraState startCamera() {
    CameraState c;
    c.position = {0.f, 0.f, 5.f};
    c.target = {0.f, 0.f, 0.f};
    c.up = {0.f, 1.f, 0.f};
    return c;
}

}  // namespace

TEST(CameraController, NoInputNoMotion) {
    CameraController cc(startCamera());
    EXPECT_FALSE(cc.update({}, 0.016f));
    EXPECT_EQ(cc.camera().position, startCamera().position);
}

TEST(CameraController, OrbitKeepsDistanceAndTarget) {
    CameraController cc(startCamera());
    CameraInput in;
    in.orbitDrag = true;
    in.mouseDx = 150.f;
    in.mouseDy = -40.f;
    EXPECT_TRUE(cc.update(in, 0.016f));
    EXPECT_NEAR(distance(cc.camera().position, cc.camera().target), 5.f, 1e-4f);
    EXPECT_EQ(cc.camera().target, startCamera().target);
    EXPECT_GT(std::abs(cc.camera().position[0]), 0.5f);  // swung sideways
}

TEST(CameraController, PitchStopsShortOfThePoles) {
    CameraController cc(startCamera());
    CameraInput in;
    in.orbitDrag = true;
    in.mouseDy = 10000.f;  // far more than 90 degrees
    cc.update(in, 0.016f);
    const auto& p = cc.camera().position;
    EXPECT_GT(p[1], 4.9f);             // nearly overhead
    EXPECT_GT(std::abs(p[2]), 1e-3f);  // but not exactly, so the view never degenerates
    EXPECT_GT(p[2], 0.f);              // and it did not flip over the top
}

TEST(CameraController, LookKeepsPosition) {
    CameraController cc(startCamera());
    CameraInput in;
    in.lookDrag = true;
    in.mouseDx = 100.f;
    cc.update(in, 0.016f);
    EXPECT_EQ(cc.camera().position, startCamera().position);
    EXPECT_GT(cc.camera().target[0], 0.1f);  // dragging right looks right (+X from this camera)
}

TEST(CameraController, ScrollDolliesTowardTarget) {
    CameraController cc(startCamera());
    CameraInput in;
    in.scroll = 2.f;
    cc.update(in, 0.016f);
    EXPECT_NEAR(distance(cc.camera().position, cc.camera().target), 5.f * 0.81f, 1e-4f);
}

TEST(CameraController, FlyMovesPositionAndTargetTogether) {
    CameraController cc(startCamera());
    cc.moveSpeed = 2.f;
    CameraInput in;
    in.forward = true;
    cc.update(in, 0.5f);
    EXPECT_NEAR(cc.camera().position[2], 4.f, 1e-5f);
    EXPECT_NEAR(cc.camera().target[2], -1.f, 1e-5f);
    in = {};
    in.right = true;
    in.fast = true;
    cc.update(in, 0.25f);
    EXPECT_NEAR(cc.camera().position[0], 2.f, 1e-5f);  // 2 units/s * 4 (fast) * 0.25 s, along +X
}
