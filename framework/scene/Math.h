// Math: the small vector/matrix vocabulary of the scene code (float2, float3, float4, int3, float4x4, Bounds3f).
// Column-vector convention (p' = M * p); float4x4 stores rows, so a GLSL mat4 (column-major) needs transposed().
// Plain aggregates of floats: a float3 is 12 bytes, a float4 16, a float4x4 64, safe to memcpy.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace ghost {

constexpr float kPi = 3.14159265358979323846f;
constexpr float kInvPi = 1.f / kPi;
constexpr float kInv2Pi = 1.f / (2.f * kPi);
constexpr float kInf = std::numeric_limits<float>::infinity();

inline float radians(float deg) { return deg * (kPi / 180.f); }
inline float degrees(float rad) { return rad * (180.f / kPi); }

struct float2 {
    float x = 0, y = 0;
    float operator[](int i) const { return (&x)[i]; }
    float& operator[](int i) { return (&x)[i]; }
};

struct float3 {
    float x = 0, y = 0, z = 0;
    float operator[](int i) const { return (&x)[i]; }
    float& operator[](int i) { return (&x)[i]; }
};

struct float4 {
    float x = 0, y = 0, z = 0, w = 0;
    float operator[](int i) const { return (&x)[i]; }
    float& operator[](int i) { return (&x)[i]; }
    float3 xyz() const { return {x, y, z}; }
};

struct int3 {
    int32_t x = 0, y = 0, z = 0;
    int32_t operator[](int i) const { return (&x)[i]; }
    int32_t& operator[](int i) { return (&x)[i]; }
    bool operator==(const int3&) const = default;
};

inline float3 operator+(float3 a, float3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline float3 operator-(float3 a, float3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline float3 operator-(float3 a) { return {-a.x, -a.y, -a.z}; }
inline float3 operator*(float3 a, float3 b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
inline float3 operator*(float3 a, float s) { return {a.x * s, a.y * s, a.z * s}; }
inline float3 operator*(float s, float3 a) { return a * s; }
inline float3 operator/(float3 a, float s) { return a * (1.f / s); }
inline float3 operator/(float3 a, float3 b) { return {a.x / b.x, a.y / b.y, a.z / b.z}; }
inline float3& operator+=(float3& a, float3 b) { return a = a + b; }
inline float3& operator-=(float3& a, float3 b) { return a = a - b; }
inline float3& operator*=(float3& a, float s) { return a = a * s; }
inline bool operator==(float3 a, float3 b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

inline float dot(float3 a, float3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline float3 cross(float3 a, float3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline float length(float3 a) { return std::sqrt(dot(a, a)); }
inline float3 normalize(float3 a) { return a / length(a); }
inline float3 min(float3 a, float3 b) { return {std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)}; }
inline float3 max(float3 a, float3 b) { return {std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)}; }
inline float maxComponent(float3 a) { return std::max(a.x, std::max(a.y, a.z)); }
inline float3 lerp(float3 a, float3 b, float t) { return a * (1.f - t) + b * t; }
// Rec. 709 / linear sRGB luminance.
inline float luminance(float3 c) { return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z; }

// Axis-aligned box; empty when min > max (the default).
struct Bounds3f {
    float3 pMin{kInf, kInf, kInf};
    float3 pMax{-kInf, -kInf, -kInf};

    bool empty() const { return pMin.x > pMax.x || pMin.y > pMax.y || pMin.z > pMax.z; }
    void expand(float3 p) { pMin = min(pMin, p), pMax = max(pMax, p); }
    void expand(const Bounds3f& b) { pMin = min(pMin, b.pMin), pMax = max(pMax, b.pMax); }
    float3 diagonal() const { return pMax - pMin; }
    float3 centroid() const { return (pMin + pMax) * 0.5f; }
    float surfaceArea() const {
        if (empty()) return 0.f;
        float3 d = diagonal();
        return 2.f * (d.x * d.y + d.y * d.z + d.z * d.x);
    }
    int maxExtentAxis() const {
        float3 d = diagonal();
        return d.x > d.y && d.x > d.z ? 0 : (d.y > d.z ? 1 : 2);
    }
    bool contains(float3 p) const {
        return p.x >= pMin.x && p.x <= pMax.x && p.y >= pMin.y && p.y <= pMax.y && p.z >= pMin.z && p.z <= pMax.z;
    }
};

struct float4x4 {
    float m[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};  // m[row][col]

    static float4x4 identity() { return {}; }
    static float4x4 translate(float3 t) {
        float4x4 r;
        r.m[0][3] = t.x, r.m[1][3] = t.y, r.m[2][3] = t.z;
        return r;
    }
    static float4x4 scale(float3 s) {
        float4x4 r;
        r.m[0][0] = s.x, r.m[1][1] = s.y, r.m[2][2] = s.z;
        return r;
    }
    // Right-handed rotation about a coordinate axis (0 = X, 1 = Y, 2 = Z) by an angle in degrees.
    static float4x4 rotateAxis(int axis, float deg) {
        float c = std::cos(radians(deg)), s = std::sin(radians(deg));
        int i = (axis + 1) % 3, j = (axis + 2) % 3;
        float4x4 r;
        r.m[i][i] = c, r.m[i][j] = -s, r.m[j][i] = s, r.m[j][j] = c;
        return r;
    }

    float4x4 operator*(const float4x4& b) const {
        float4x4 r;
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) {
                float s = 0;
                for (int k = 0; k < 4; ++k) s += m[i][k] * b.m[k][j];
                r.m[i][j] = s;
            }
        return r;
    }
    float4 operator*(const float4& v) const {
        float4 r;
        for (int i = 0; i < 4; ++i) r[i] = m[i][0] * v.x + m[i][1] * v.y + m[i][2] * v.z + m[i][3] * v.w;
        return r;
    }
    float3 transformPoint(float3 p) const {
        float4 r = (*this) * float4{p.x, p.y, p.z, 1.f};
        return r.w == 1.f ? r.xyz() : r.xyz() / r.w;
    }
    float3 transformVector(float3 v) const {
        return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z, m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
                m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
    }
    float4x4 transposed() const {
        float4x4 r;
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) r.m[i][j] = m[j][i];
        return r;
    }
    // General 4x4 inverse (cofactors); a singular matrix returns all zeros.
    float4x4 inverse() const;
    bool operator==(const float4x4& o) const {
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j)
                if (m[i][j] != o.m[i][j]) return false;
        return true;
    }
};

// The 8 corners of a box through a transform.
inline Bounds3f transformBounds(const float4x4& M, const Bounds3f& b) {
    Bounds3f r;
    if (b.empty()) return r;
    for (int c = 0; c < 8; ++c)
        r.expand(M.transformPoint({c & 1 ? b.pMax.x : b.pMin.x, c & 2 ? b.pMax.y : b.pMin.y, c & 4 ? b.pMax.z : b.pMin.z}));
    return r;
}

inline float4x4 float4x4::inverse() const {
    const float* a = &m[0][0];
    float inv[16];
    inv[0] = a[5] * a[10] * a[15] - a[5] * a[11] * a[14] - a[9] * a[6] * a[15] + a[9] * a[7] * a[14] + a[13] * a[6] * a[11] - a[13] * a[7] * a[10];
    inv[4] = -a[4] * a[10] * a[15] + a[4] * a[11] * a[14] + a[8] * a[6] * a[15] - a[8] * a[7] * a[14] - a[12] * a[6] * a[11] + a[12] * a[7] * a[10];
    inv[8] = a[4] * a[9] * a[15] - a[4] * a[11] * a[13] - a[8] * a[5] * a[15] + a[8] * a[7] * a[13] + a[12] * a[5] * a[11] - a[12] * a[7] * a[9];
    inv[12] = -a[4] * a[9] * a[14] + a[4] * a[10] * a[13] + a[8] * a[5] * a[14] - a[8] * a[6] * a[13] - a[12] * a[5] * a[10] + a[12] * a[6] * a[9];
    inv[1] = -a[1] * a[10] * a[15] + a[1] * a[11] * a[14] + a[9] * a[2] * a[15] - a[9] * a[3] * a[14] - a[13] * a[2] * a[11] + a[13] * a[3] * a[10];
    inv[5] = a[0] * a[10] * a[15] - a[0] * a[11] * a[14] - a[8] * a[2] * a[15] + a[8] * a[3] * a[14] + a[12] * a[2] * a[11] - a[12] * a[3] * a[10];
    inv[9] = -a[0] * a[9] * a[15] + a[0] * a[11] * a[13] + a[8] * a[1] * a[15] - a[8] * a[3] * a[13] - a[12] * a[1] * a[11] + a[12] * a[3] * a[9];
    inv[13] = a[0] * a[9] * a[14] - a[0] * a[10] * a[13] - a[8] * a[1] * a[14] + a[8] * a[2] * a[13] + a[12] * a[1] * a[10] - a[12] * a[2] * a[9];
    inv[2] = a[1] * a[6] * a[15] - a[1] * a[7] * a[14] - a[5] * a[2] * a[15] + a[5] * a[3] * a[14] + a[13] * a[2] * a[7] - a[13] * a[3] * a[6];
    inv[6] = -a[0] * a[6] * a[15] + a[0] * a[7] * a[14] + a[4] * a[2] * a[15] - a[4] * a[3] * a[14] - a[12] * a[2] * a[7] + a[12] * a[3] * a[6];
    inv[10] = a[0] * a[5] * a[15] - a[0] * a[7] * a[13] - a[4] * a[1] * a[15] + a[4] * a[3] * a[13] + a[12] * a[1] * a[7] - a[12] * a[3] * a[5];
    inv[14] = -a[0] * a[5] * a[14] + a[0] * a[6] * a[13] + a[4] * a[1] * a[14] - a[4] * a[2] * a[13] - a[12] * a[1] * a[6] + a[12] * a[2] * a[5];
    inv[3] = -a[1] * a[6] * a[11] + a[1] * a[7] * a[10] + a[5] * a[2] * a[11] - a[5] * a[3] * a[10] - a[9] * a[2] * a[7] + a[9] * a[3] * a[6];
    inv[7] = a[0] * a[6] * a[11] - a[0] * a[7] * a[10] - a[4] * a[2] * a[11] + a[4] * a[3] * a[10] + a[8] * a[2] * a[7] - a[8] * a[3] * a[6];
    inv[11] = -a[0] * a[5] * a[11] + a[0] * a[7] * a[9] + a[4] * a[1] * a[11] - a[4] * a[3] * a[9] - a[8] * a[1] * a[7] + a[8] * a[3] * a[5];
    inv[15] = a[0] * a[5] * a[10] - a[0] * a[6] * a[9] - a[4] * a[1] * a[10] + a[4] * a[2] * a[9] + a[8] * a[1] * a[6] - a[8] * a[2] * a[5];
    float det = a[0] * inv[0] + a[1] * inv[4] + a[2] * inv[8] + a[3] * inv[12];
    float4x4 r;
    if (det == 0.f) {
        for (auto& row : r.m)
            for (float& v : row) v = 0.f;
        return r;
    }
    float invDet = 1.f / det;
    for (int i = 0; i < 16; ++i) (&r.m[0][0])[i] = inv[i] * invDet;
    return r;
}

}  // namespace ghost
