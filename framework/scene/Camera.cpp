// Camera: keyframes, matrices, jitter, primary rays.
#include "scene/Camera.h"

#include <algorithm>
#include <cmath>

namespace ghost {

namespace {

float radicalInverse(uint32_t base, uint32_t i) {
    float inv = 1.f / float(base), f = inv, r = 0.f;
    while (i > 0) {
        r += f * float(i % base);
        i /= base;
        f *= inv;
    }
    return r;
}

// Cubic Hermite with Catmull-Rom tangents for non-uniform keyframe times.
float3 spline(const std::vector<CameraKeyframe>& k, size_t i, float s, bool target) {
    auto at = [&](size_t j) { return target ? k[j].target : k[j].position; };
    const size_t n = k.size();
    const float t0 = k[i].time, t1 = k[i + 1].time, dt = t1 - t0;
    auto tangent = [&](size_t j) {
        size_t a = j == 0 ? 0 : j - 1, b = std::min(j + 1, n - 1);
        float span = k[b].time - k[a].time;
        return span > 0 ? (at(b) - at(a)) / span : float3{};
    };
    const float3 p0 = at(i), p1 = at(i + 1), m0 = tangent(i) * dt, m1 = tangent(i + 1) * dt;
    const float s2 = s * s, s3 = s2 * s;
    return p0 * (2 * s3 - 3 * s2 + 1) + m0 * (s3 - 2 * s2 + s) + p1 * (-2 * s3 + 3 * s2) + m1 * (s3 - s2);
}

}  // namespace

float2 haltonJitter(uint32_t frameIndex) {
    const uint32_t i = frameIndex % 1024 + 1;
    return {radicalInverse(2, i) - 0.5f, radicalInverse(3, i) - 0.5f};
}

Camera::Camera(const CameraDesc& desc, uint32_t width, uint32_t height) : mDesc(desc), mWidth(width), mHeight(height) {
    mState = stateAt(0.0);
    computeMatrices();
    mPrevViewProj = viewProj();
    mPrevBasis = basis();
}

CameraState Camera::stateAt(double time) const {
    CameraState s{mDesc.position, mDesc.target, mDesc.up, mDesc.fovY};
    const auto& k = mDesc.keyframes;
    if (k.empty()) return s;
    const float t = float(time);
    if (k.size() == 1 || t <= k.front().time) {
        s.position = k.front().position, s.target = k.front().target;
    } else if (t >= k.back().time) {
        s.position = k.back().position, s.target = k.back().target;
    } else {
        size_t i = size_t(std::upper_bound(k.begin(), k.end(), t, [](float v, const CameraKeyframe& f) { return v < f.time; }) -
                          k.begin()) - 1;
        const float u = (t - k[i].time) / (k[i + 1].time - k[i].time);
        s.position = spline(k, i, u, false);
        s.target = spline(k, i, u, true);
    }
    return s;
}

void Camera::setResolution(uint32_t width, uint32_t height) {
    mWidth = std::max(width, 1u), mHeight = std::max(height, 1u);
    computeMatrices();
}

void Camera::update(double time, uint32_t frameIndex, bool jitter) {
    const float4x4 previous = viewProj();
    const Basis previousBasis = basis();
    mState = mOverride ? *mOverride : stateAt(time);
    mFrameIndex = frameIndex;
    mJitter = jitter ? haltonJitter(frameIndex) : float2{};
    computeMatrices();
    mPrevViewProj = mHasPrevious ? previous : viewProj();
    mPrevBasis = mHasPrevious ? previousBasis : basis();
    mHasPrevious = true;
}

void Camera::computeMatrices() {
    // View: rows are the camera axes (right, up, back) in world space.
    const float3 f = normalize(mState.target - mState.position);
    float3 r = cross(f, mState.up);
    if (length(r) < 1e-6f) r = cross(f, std::fabs(f.y) < 0.9f ? float3{0, 1, 0} : float3{1, 0, 0});
    r = normalize(r);
    const float3 u = cross(r, f);
    mView = float4x4::identity();
    for (int c = 0; c < 3; ++c) mView.m[0][c] = r[c], mView.m[1][c] = u[c], mView.m[2][c] = -f[c];
    mView.m[0][3] = -dot(r, mState.position);
    mView.m[1][3] = -dot(u, mState.position);
    mView.m[2][3] = dot(f, mState.position);

    // Vulkan projection: clip y points down, depth 0 at the near plane and 1 at the far plane.
    const float g = 1.f / std::tan(radians(mState.fovY) * 0.5f), aspect = float(mWidth) / float(mHeight);
    const float n = nearPlane, fa = farPlane;
    mProj = float4x4{};
    mProj.m[0][0] = g / aspect;
    mProj.m[1][1] = -g;
    mProj.m[2][2] = fa / (n - fa);
    mProj.m[2][3] = n * fa / (n - fa);
    mProj.m[3][2] = -1.f;
    mProj.m[3][3] = 0.f;
}

Ray Camera::primaryRay(float px, float py) const {
    const float3 f = normalize(mState.target - mState.position);
    const float3 r{mView.m[0][0], mView.m[0][1], mView.m[0][2]}, u{mView.m[1][0], mView.m[1][1], mView.m[1][2]};
    const float tanHalf = std::tan(radians(mState.fovY) * 0.5f), aspect = float(mWidth) / float(mHeight);
    const float x = 2.f * px / float(mWidth) - 1.f, y = 2.f * py / float(mHeight) - 1.f;
    Ray ray;
    ray.o = mState.position;
    ray.d = normalize(f + r * (x * tanHalf * aspect) - u * (y * tanHalf));
    return ray;
}

Camera::Basis Camera::basis() const {
    const CameraGpuData d = gpuData();
    return {d.position, d.right, d.up, d.forward, d.tanHalfFovY, d.aspect};
}

CameraGpuData Camera::gpuData() const {
    CameraGpuData d;
    d.view = mView.transposed();
    d.proj = mProj.transposed();
    d.viewProj = viewProj().transposed();
    d.invViewProj = viewProj().inverse().transposed();
    d.prevViewProj = mPrevViewProj.transposed();
    d.position = mState.position;
    d.tanHalfFovY = std::tan(radians(mState.fovY) * 0.5f);
    d.right = {mView.m[0][0], mView.m[0][1], mView.m[0][2]};
    d.up = {mView.m[1][0], mView.m[1][1], mView.m[1][2]};
    d.forward = -float3{mView.m[2][0], mView.m[2][1], mView.m[2][2]};
    d.aspect = float(mWidth) / float(mHeight);
    d.frameIndex = mFrameIndex;
    d.jitter = mJitter;
    d.resolution = {float(mWidth), float(mHeight)};
    d.prevPosition = mPrevBasis.position, d.prevTanHalfFovY = mPrevBasis.tanHalfFovY;
    d.prevRight = mPrevBasis.right, d.prevAspect = mPrevBasis.aspect;
    d.prevUp = mPrevBasis.up, d.prevForward = mPrevBasis.forward;
    return d;
}

}  // namespace ghost
