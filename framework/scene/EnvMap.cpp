// EnvMap: lat-long radiance with marginal/conditional CDFs.
#include "scene/EnvMap.h"

#include <algorithm>
#include <cmath>

#include "core/Error.h"
#include "core/Image.h"
#include "core/Log.h"

namespace ghost {

float2 EnvMap::directionToUv(float3 d) {
    float u = 0.5f + std::atan2(d.x, -d.z) * kInv2Pi;
    float v = std::acos(std::clamp(d.y, -1.f, 1.f)) * kInvPi;
    return {u - std::floor(u), v};  // u wraps into [0, 1)
}

float3 EnvMap::uvToDirection(float2 uv) {
    const float phi = 2.f * kPi * (uv.x - 0.5f), theta = kPi * uv.y;
    const float sinTheta = std::sin(theta);
    return {sinTheta * std::sin(phi), std::cos(theta), -sinTheta * std::cos(phi)};
}

float3 EnvMap::toWorld(float3 d) const {
    const float c = std::cos(mRotate), s = std::sin(mRotate);
    return {c * d.x + s * d.z, d.y, -s * d.x + c * d.z};
}

float3 EnvMap::toMap(float3 d) const {
    const float c = std::cos(mRotate), s = std::sin(mRotate);
    return {c * d.x - s * d.z, d.y, s * d.x + c * d.z};
}

EnvMap EnvMap::constant(float3 radiance) {
    EnvMap e;
    e.mConstant = radiance;
    e.mAverage = radiance;
    e.mLuminanceIntegral = 4.f * kPi * luminance(radiance);
    return e;
}

EnvMap EnvMap::fromFile(const std::filesystem::path& path, float intensity, float rotateDegrees,
                        const std::string& context) {
    Image image;
    try {
        image = readExr(path);
    } catch (const Error& e) {
        fail(context.empty() ? "" : context + ": ", "environment: ", e.what());
    }
    if (image.width < 2 || image.height < 1)
        fail(context.empty() ? "" : context + ": ", "environment EXR '", path.string(), "': image too small for a lat-long map");
    if (image.width != 2 * image.height)
        log::warn("environment EXR '", path.string(), "': ", image.width, "x", image.height,
                  " is not 2:1; it is still read as lat-long");
    return fromTexels(image.width, image.height, std::move(image.rgba), intensity, rotateDegrees);
}

EnvMap EnvMap::fromTexels(uint32_t width, uint32_t height, std::vector<float> rgba, float intensity, float rotateDegrees) {
    GHOST_ASSERT(width > 0 && height > 0 && rgba.size() == size_t(width) * height * 4, "bad texel array");
    EnvMap e;
    e.mWidth = width, e.mHeight = height;
    e.mRotate = radians(rotateDegrees);
    size_t clamped = 0;
    for (size_t i = 0; i < rgba.size(); ++i) {
        float& v = rgba[i];
        if ((i & 3) == 3) { v = 1.f; continue; }
        if (!(v >= 0.f) || !std::isfinite(v)) v = 0.f, ++clamped;
        v *= intensity;
    }
    if (clamped) log::debug("environment: ", clamped, " negative or non-finite texel channels set to 0");
    e.mTexels = std::move(rgba);
    e.buildDistribution();
    return e;
}

void EnvMap::buildDistribution() {
    const uint32_t W = mWidth, H = mHeight;
    mFunc.assign(size_t(W) * H, 0.f);
    mConditionalCdf.assign(size_t(H) * (W + 1), 0.f);
    mMarginalCdf.assign(H + 1, 0.f);
    mRowIntegral.assign(H, 0.f);
    double lumIntegral = 0;
    double avg[3] = {0, 0, 0};
    for (uint32_t y = 0; y < H; ++y) {
        const float sinTheta = std::sin(kPi * (float(y) + 0.5f) / float(H));
        const double dOmega = 2.0 * kPi / W * (std::cos(kPi * double(y) / H) - std::cos(kPi * double(y + 1) / H));
        for (uint32_t x = 0; x < W; ++x) {
            const float* t = &mTexels[(size_t(y) * W + x) * 4];
            const float lum = luminance({t[0], t[1], t[2]});
            mFunc[size_t(y) * W + x] = lum * sinTheta;
            lumIntegral += lum * dOmega;
            for (int c = 0; c < 3; ++c) avg[c] += t[c] * dOmega;
        }
    }
    mLuminanceIntegral = float(lumIntegral);
    mAverage = {float(avg[0] / (4 * kPi)), float(avg[1] / (4 * kPi)), float(avg[2] / (4 * kPi))};

    // A black map still needs a valid distribution: sample by solid angle.
    double total = 0;
    for (float f : mFunc) total += f;
    if (!(total > 0))
        for (uint32_t y = 0; y < H; ++y)
            for (uint32_t x = 0; x < W; ++x) mFunc[size_t(y) * W + x] = std::sin(kPi * (float(y) + 0.5f) / float(H));

    // Conditional CDFs per row, then the marginal over the row integrals (sums in double).
    std::vector<double> rowSum(H, 0.0);
    for (uint32_t y = 0; y < H; ++y) {
        float* cdf = &mConditionalCdf[size_t(y) * (W + 1)];
        double acc = 0;
        for (uint32_t x = 0; x < W; ++x) acc += mFunc[size_t(y) * W + x];
        rowSum[y] = acc;
        double run = 0;
        for (uint32_t x = 0; x < W; ++x) {
            run += mFunc[size_t(y) * W + x];
            cdf[x + 1] = acc > 0 ? float(run / acc) : float(x + 1) / float(W);
        }
        cdf[W] = 1.f;
        mRowIntegral[y] = float(acc / W);
    }
    double all = 0;
    for (double r : rowSum) all += r;
    double run = 0;
    for (uint32_t y = 0; y < H; ++y) {
        run += rowSum[y];
        mMarginalCdf[y + 1] = float(run / all);
    }
    mMarginalCdf[H] = 1.f;
    mIntegral = float(all / (double(W) * H));
}

namespace {
// Index i with cdf[i] <= u < cdf[i + 1] among n intervals, skipping empty ones; returns the offset within it.
uint32_t findInterval(const float* cdf, uint32_t n, float u, float& offset) {
    const float* it = std::upper_bound(cdf + 1, cdf + n + 1, u);
    uint32_t i = uint32_t(std::min<ptrdiff_t>(it - cdf - 1, ptrdiff_t(n) - 1));
    const float width = cdf[i + 1] - cdf[i];
    offset = width > 0 ? std::clamp((u - cdf[i]) / width, 0.f, 1.f) : 0.5f;
    return i;
}
}  // namespace

EnvMap::Sample EnvMap::sample(float2 u) const {
    Sample s;
    if (isConstant()) {
        // Uniform over the sphere.
        const float z = 1.f - 2.f * u.x, r = std::sqrt(std::max(0.f, 1.f - z * z)), phi = 2.f * kPi * u.y;
        s.direction = {r * std::cos(phi), z, r * std::sin(phi)};
        s.radiance = mConstant;
        s.pdf = 1.f / (4.f * kPi);
        return s;
    }
    float dv, du;
    const uint32_t y = findInterval(mMarginalCdf.data(), mHeight, u.y, dv);
    const uint32_t x = findInterval(&mConditionalCdf[size_t(y) * (mWidth + 1)], mWidth, u.x, du);
    const float2 uv{(float(x) + du) / float(mWidth), (float(y) + dv) / float(mHeight)};
    const float sinTheta = std::sin(kPi * uv.y);
    s.direction = toWorld(uvToDirection(uv));
    const float* t = &mTexels[(size_t(y) * mWidth + x) * 4];
    s.radiance = {t[0], t[1], t[2]};
    const float pdfUv = mFunc[size_t(y) * mWidth + x] / mIntegral;
    s.pdf = sinTheta > 0.f ? pdfUv / (2.f * kPi * kPi * sinTheta) : 0.f;
    return s;
}

float EnvMap::pdf(float3 d) const {
    if (isConstant()) return 1.f / (4.f * kPi);
    const float3 m = toMap(d);
    const float2 uv = directionToUv(m);
    const uint32_t x = std::min(uint32_t(uv.x * float(mWidth)), mWidth - 1);
    const uint32_t y = std::min(uint32_t(uv.y * float(mHeight)), mHeight - 1);
    const float sinTheta = std::sqrt(std::max(0.f, 1.f - m.y * m.y));
    if (!(sinTheta > 0.f)) return 0.f;
    return mFunc[size_t(y) * mWidth + x] / mIntegral / (2.f * kPi * kPi * sinTheta);
}

float3 EnvMap::eval(float3 d) const {
    if (isConstant()) return mConstant;
    const float2 uv = directionToUv(toMap(d));
    const uint32_t x = std::min(uint32_t(uv.x * float(mWidth)), mWidth - 1);
    const uint32_t y = std::min(uint32_t(uv.y * float(mHeight)), mHeight - 1);
    const float* t = &mTexels[(size_t(y) * mWidth + x) * 4];
    return {t[0], t[1], t[2]};
}

EnvMapGpuParams EnvMap::gpuParams() const {
    EnvMapGpuParams p;
    p.width = mWidth, p.height = mHeight;
    p.rotateRadians = mRotate;
    p.integral = mIntegral;
    p.constantRadiance = mConstant;
    p.isConstant = isConstant() ? 1u : 0u;
    return p;
}

}  // namespace ghost
