// CameraController: orbit, look and fly on plain vectors (see CameraController.h).
#include "editor/CameraController.h"

#include <algorithm>
#include <cmath>

namespace ghost::editor {

namespace {

using V3 = std::array<float, 3>;
V3 add(V3 a, V3 b) {
    return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
V3 sub(V3 a, V3 b) {
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
V3 mul(V3 a, float s) {
    return {a[0] * s, a[1] * s, a[2] * s};
}
float dot(V3 a, V3 b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
V3 cross(V3 a, V3 b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
float length(V3 a) {
    return std::sqrt(dot(a, a));
}
V3 normalize(V3 a) {
    const float l = length(a);
    return l > 0.f ? mul(a, 1.f / l) : V3{0.f, 0.f, -1.f};
}

// Rotates v about the unit axis by angle (Rodrigues).
V3 rotate(V3 v, V3 axis, float angle) {
    const float c = std::cos(angle), s = std::sin(angle);
    return add(add(mul(v, c), mul(cross(axis, v), s)), mul(axis, dot(axis, v) * (1.f - c)));
}

// Turns direction d by yaw about `up` and pitch about the camera's right axis, keeping it off the poles.
V3 turn(V3 d, V3 up, float yaw, float pitch) {
    d = rotate(d, up, yaw);
    const V3 right = normalize(cross(d, up));
    const float maxPitch = 1.55f;  // ~89 degrees
    const float current = std::asin(std::clamp(dot(normalize(d), up), -1.f, 1.f));
    pitch = std::clamp(current + pitch, -maxPitch, maxPitch) - current;
    return rotate(d, right, pitch);
}

}  // namespace

void CameraController::set(const CameraState& camera) {
    mCamera = camera;
    mCamera.up = normalize(mCamera.up);
    if (length(sub(mCamera.target, mCamera.position)) < minDistance)
        mCamera.target = add(mCamera.position, V3{0.f, 0.f, -1.f});
}

bool CameraController::update(const CameraInput& in, float dt) {
    const CameraState before = mCamera;
    V3& pos = mCamera.position;
    V3& target = mCamera.target;
    const V3 up = mCamera.up;

    // Orbit: the offset from the target turns; dragging right moves the camera left around it.
    if (in.orbitDrag && (in.mouseDx != 0.f || in.mouseDy != 0.f)) {
        const V3 offset = sub(pos, target);
        pos = add(target, turn(offset, up, -in.mouseDx * rotateSpeed, in.mouseDy * rotateSpeed));
    }
    // Look: the view direction turns about the camera.
    if (in.lookDrag && (in.mouseDx != 0.f || in.mouseDy != 0.f)) {
        const V3 view = sub(target, pos);
        target = add(pos, turn(view, up, -in.mouseDx * rotateSpeed, -in.mouseDy * rotateSpeed));
    }
    // Dolly toward the target.
    if (in.scroll != 0.f) {
        const V3 offset = sub(pos, target);
        const float d = std::max(length(offset) * std::pow(dollyFactor, in.scroll), minDistance);
        pos = add(target, mul(normalize(offset), d));
    }
    // Fly: translate position and target together.
    const V3 forward = normalize(sub(target, pos));
    const V3 right = normalize(cross(forward, up));
    V3 move{0.f, 0.f, 0.f};
    if (in.forward) move = add(move, forward);
    if (in.back) move = sub(move, forward);
    if (in.right) move = add(move, right);
    if (in.left) move = sub(move, right);
    if (in.up) move = add(move, up);
    if (in.down) move = sub(move, up);
    if (length(move) > 0.f) {
        const V3 step = mul(normalize(move), moveSpeed * (in.fast ? 4.f : 1.f) * dt);
        pos = add(pos, step);
        target = add(target, step);
    }
    return pos != before.position || target != before.target;
}

}  // namespace ghost::editor
