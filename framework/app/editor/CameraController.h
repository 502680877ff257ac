// CameraController: turns mouse and keyboard input into camera motion, on plain position/target/up numbers (no
// window system, no scene types, so it is unit-tested on its own and fed by whatever owns the input).
// - Orbit: drag with the left button turns the camera around its target; the scroll wheel dollies toward it.
// - Look:  drag with the right button turns the view around the camera's position (the target moves).
// - Fly:   W/S forward and back, A/D left and right, Q/E down and up (along the camera's up vector); Shift is
//          4x faster. Position and target move together, so orbiting afterwards pivots around the new target.
#pragma once

#include <array>

#include "editor/EditorRenderer.h"

namespace ghost::editor {

struct CameraInput {
    float mouseDx = 0.f, mouseDy = 0.f;  // pixels since the last update
    bool orbitDrag = false;              // left button held
    bool lookDrag = false;               // right button held
    float scroll = 0.f;                  // wheel steps (positive: toward the target)
    bool forward = false, back = false, left = false, right = false, down = false, up = false, fast = false;
};

class CameraController {
public:
    explicit CameraController(const CameraState& camera = {}) { set(camera); }

    void set(const CameraState& camera);
    const CameraState& camera() const { return mCamera; }
    // Applies one frame of input over dt seconds; returns true when the camera moved.
    bool update(const CameraInput& input, float dt);

    float moveSpeed = 2.f;       // world units per second
    float rotateSpeed = 0.005f;  // radians per pixel of drag
    float dollyFactor = 0.9f;    // distance multiplier per scroll step toward the target
    float minDistance = 0.05f;

private:
    CameraState mCamera;
};

}  // namespace ghost::editor
