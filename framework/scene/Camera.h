// Camera: a pinhole camera (position, target, up, vertical fovY in degrees) with keyframed animation
// (positions and targets interpolated by a Catmull-Rom spline over the keyframe times, held before the first
// and after the last), view/projection matrices for Vulkan (right-handed view looking down -Z, clip y down so
// pixel (0,0) is the top-left, depth 0..1), the previous frame's matrices for motion vectors, and a sub-pixel
// jitter sequence (Halton 2,3). Matrices are unjittered; the jitter is applied to primary rays only.
//
// GPU layout (std430): CameraGpuData, matrices column-major (as GLSL mat4 expects).
#pragma once

#include <optional>

#include "scene/BVH.h"
#include "scene/Math.h"
#include "scene/SceneFile.h"

namespace ghost {

struct CameraState {
    float3 position, target, up{0, 1, 0};
    float fovY = 45.f;
};

struct alignas(16) CameraGpuData {
    float4x4 view, proj, viewProj, invViewProj, prevViewProj;  // column-major
    float3 position;
    float tanHalfFovY = 0;
    float3 right;  // unit camera axes in world space
    float aspect = 1;
    float3 up;
    uint32_t frameIndex = 0;
    float3 forward;
    float pad = 0;
    float2 jitter;      // pixels, in [-0.5, 0.5]
    float2 resolution;  // pixels
    // The previous frame's camera (as `position` .. `forward` above; equal to them on the first frame): rays of
    // the previous domain for ReSTIR's temporal MIS.
    float3 prevPosition;
    float prevTanHalfFovY = 0;
    float3 prevRight;
    float prevAspect = 1;
    float3 prevUp;
    float pad1 = 0;
    float3 prevForward;
    float pad2 = 0;
};
static_assert(sizeof(CameraGpuData) == 5 * 64 + 4 * 16 + 16 + 4 * 16, "std430 layout");

// Halton (2, 3) point `index` (1-based internally) shifted to [-0.5, 0.5]^2.
float2 haltonJitter(uint32_t frameIndex);

class Camera {
public:
    Camera() = default;
    Camera(const CameraDesc& desc, uint32_t width, uint32_t height);

    bool animated() const { return mDesc.keyframes.size() > 1; }
    const CameraDesc& desc() const { return mDesc; }
    // New pose, field of view or keyframes (a script's edit): the next update() starts without a previous frame.
    void setDesc(const CameraDesc& desc) {
        mDesc = desc;
        mHasPrevious = false;
    }
    CameraState stateAt(double time) const;
    // A user-controlled camera (the editor's) replaces the keyframes until cleared.
    void setOverride(std::optional<CameraState> state) { mOverride = std::move(state); }
    const std::optional<CameraState>& cameraOverride() const { return mOverride; }
    // Moves the current matrices to "previous" and computes those of `time`; frame 0 has previous = current.
    void update(double time, uint32_t frameIndex, bool jitter = true);
    void setResolution(uint32_t width, uint32_t height);

    const CameraState& state() const { return mState; }
    const float4x4& view() const { return mView; }
    const float4x4& proj() const { return mProj; }
    float4x4 viewProj() const { return mProj * mView; }
    const float4x4& prevViewProj() const { return mPrevViewProj; }
    float2 jitter() const { return mJitter; }

    // The primary ray through continuous pixel coordinates (px, py) in [0, W] x [0, H], (0, 0) top-left,
    // jitter not included (add jitter() to the pixel centre yourself).
    Ray primaryRay(float px, float py) const;
    CameraGpuData gpuData() const;

    float nearPlane = 0.01f, farPlane = 1.0e4f;

private:
    void computeMatrices();

    CameraDesc mDesc;
    uint32_t mWidth = 1, mHeight = 1;
    CameraState mState;
    float4x4 mView, mProj, mPrevViewProj;
    // The previous frame's position and axes, as CameraGpuData holds them.
    struct Basis {
        float3 position, right, up, forward;
        float tanHalfFovY = 0, aspect = 1;
    } mPrevBasis;
    Basis basis() const;
    float2 mJitter;
    uint32_t mFrameIndex = 0;
    bool mHasPrevious = false;
    std::optional<CameraState> mOverride;
};

}  // namespace ghost
