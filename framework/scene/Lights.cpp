// Lights: light packing, power CDF, and per-light sampling and pdfs.
#include "scene/Lights.h"

#include <algorithm>
#include <cmath>

#include "core/Error.h"

namespace ghost {

namespace {

float smoothStep(float a, float b, float x) {
    if (a == b) return x < a ? 0.f : 1.f;
    float t = std::clamp((x - a) / (b - a), 0.f, 1.f);
    return t * t * (3.f - 2.f * t);
}

bool isArea(const PackedLight& l) {
    return l.type == uint32_t(PackedLightType::Quad) || l.type == uint32_t(PackedLightType::Triangle);
}

}  // namespace

float lightPower(const PackedLight& l) {
    const float lum = luminance(l.emission);
    switch (PackedLightType(l.type)) {
    case PackedLightType::Quad:
    case PackedLightType::Triangle: return lum * kPi * l.area * ((l.flags & kLightTwoSided) ? 2.f : 1.f);
    case PackedLightType::Point: return lum * 4.f * kPi;
    case PackedLightType::Spot:
        return lum * 2.f * kPi * ((1.f - l.cosFalloffStart) + (l.cosFalloffStart - l.cosFalloffEnd) / 2.f);
    case PackedLightType::Environment: return l.power;
    }
    return 0.f;
}

float3 areaLightRadiance(const PackedLight& l, float3 n, float3 w) {
    if (!(l.flags & kLightTwoSided) && dot(n, w) <= 0.f) return {0, 0, 0};
    return l.emission;
}

LightSample sampleLight(const PackedLight& l, float3 ref, float2 u) {
    LightSample s;
    if (isArea(l)) {
        // Uniform by area: the parallelogram directly, the triangle through the square-root warp.
        float b1 = u.x, b2 = u.y;
        if (l.type == uint32_t(PackedLightType::Triangle)) {
            const float su = std::sqrt(u.x);
            b1 = 1.f - su, b2 = u.y * su;
        }
        s.p = l.position + l.e1 * b1 + l.e2 * b2;
        s.n = normalize(cross(l.e1, l.e2));
        float3 d = s.p - ref;
        s.distance = length(d);
        if (!(s.distance > 0.f)) return s;
        s.wi = d / s.distance;
        const float cosL = std::fabs(dot(s.n, s.wi));
        s.L = areaLightRadiance(l, s.n, -s.wi);
        s.pdf = cosL > 0.f ? s.distance * s.distance / (l.area * cosL) : 0.f;
        return s;
    }
    GHOST_ASSERT(l.type != uint32_t(PackedLightType::Environment), "sample the environment through EnvMap");
    s.delta = true;
    s.p = l.position;
    float3 d = s.p - ref;
    s.distance = length(d);
    if (!(s.distance > 0.f)) return s;
    s.wi = d / s.distance;
    s.pdf = 1.f;
    float scale = 1.f / (s.distance * s.distance);
    if (l.type == uint32_t(PackedLightType::Spot))
        scale *= smoothStep(l.cosFalloffEnd, l.cosFalloffStart, dot(l.e1, -s.wi));
    s.L = l.emission * scale;
    return s;
}

float lightPdf(const PackedLight& l, float3 ref, float3 p, float3 n) {
    if (!isArea(l)) return 0.f;
    float3 d = p - ref;
    float dist2 = dot(d, d);
    if (!(dist2 > 0.f)) return 0.f;
    float cosL = std::fabs(dot(n, d)) / std::sqrt(dist2);
    return cosL > 0.f ? dist2 / (l.area * cosL) : 0.f;
}

LightList LightList::build(const std::vector<LightDesc>& descs, const TriangleMesh& mesh, float environmentPower,
                           float3 environmentRadiance) {
    LightList list;
    for (const LightDesc& d : descs) {
        PackedLight l;
        l.emission = d.emission;
        switch (d.type) {
        case LightType::Quad:
            l.type = uint32_t(PackedLightType::Quad);
            l.position = d.position - d.u * 0.5f - d.v * 0.5f;
            l.e1 = d.u, l.e2 = d.v;
            l.area = length(cross(d.u, d.v));
            l.flags = d.twoSided ? kLightTwoSided : 0;
            break;
        case LightType::Point:
            l.type = uint32_t(PackedLightType::Point);
            l.position = d.position;
            break;
        case LightType::Spot:
            l.type = uint32_t(PackedLightType::Spot);
            l.position = d.position;
            l.e1 = normalize(d.direction);
            l.cosFalloffStart = std::cos(radians(d.falloffAngle));
            l.cosFalloffEnd = std::cos(radians(d.coneAngle));
            break;
        }
        list.mLights.push_back(l);
    }
    // Emissive triangles: one light each.
    list.mTriangleLight.assign(mesh.triangleCount(), ~0u);
    for (uint32_t t = 0; t < mesh.triangleCount(); ++t) {
        const uint32_t m = mesh.materialIds[t];
        if (!mesh.materials[m].emissive()) continue;
        PackedLight l;
        l.type = uint32_t(PackedLightType::Triangle);
        l.position = mesh.position(t, 0);
        l.e1 = mesh.position(t, 1) - l.position;
        l.e2 = mesh.position(t, 2) - l.position;
        l.area = 0.5f * length(cross(l.e1, l.e2));
        if (!(l.area > 0.f)) continue;  // degenerate: never hit, never sampled
        l.flags = m < mesh.materialDoubleSided.size() && mesh.materialDoubleSided[m] ? kLightTwoSided : 0;
        l.emission = mesh.materials[m].emission;
        l.triangle = t;
        list.mTriangleLight[t] = uint32_t(list.mLights.size());
        list.mLights.push_back(l);
    }
    if (environmentPower > 0.f) {
        PackedLight l;
        l.type = uint32_t(PackedLightType::Environment);
        l.emission = environmentRadiance;
        l.power = environmentPower;
        list.mEnvironmentIndex = uint32_t(list.mLights.size());
        list.mLights.push_back(l);
    }

    // Power CDF (accumulated in double; uniform when every light is black).
    std::vector<double> power(list.mLights.size());
    double total = 0;
    for (size_t i = 0; i < power.size(); ++i) {
        list.mLights[i].power = lightPower(list.mLights[i]);
        power[i] = std::max(0.0, double(list.mLights[i].power));
        total += power[i];
    }
    if (total <= 0) {
        std::fill(power.begin(), power.end(), 1.0);
        total = double(power.size());
    }
    list.mTotalPower = float(total);
    list.mCdf.assign(power.size() + 1, 0.f);
    double acc = 0;
    for (size_t i = 0; i < power.size(); ++i) {
        acc += power[i];
        list.mCdf[i + 1] = float(acc / total);
    }
    if (!power.empty()) list.mCdf.back() = 1.f;
    return list;
}

uint32_t LightList::sample(float u, float& pmfOut) const {
    GHOST_ASSERT(!mLights.empty(), "sampling an empty light list");
    // First entry whose cdf[i + 1] > u (zero-probability entries are skipped).
    auto it = std::upper_bound(mCdf.begin() + 1, mCdf.end(), u);
    uint32_t i = uint32_t(std::min<ptrdiff_t>(it - mCdf.begin() - 1, ptrdiff_t(mLights.size()) - 1));
    pmfOut = mCdf[i + 1] - mCdf[i];
    return i;
}

float LightList::pmf(uint32_t index) const {
    if (index >= mLights.size()) return 0.f;
    return mCdf[index + 1] - mCdf[index];
}

}  // namespace ghost
