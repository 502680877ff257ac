// EnvMap: the environment's radiance (a lat-long EXR or a constant colour) and its importance-sampling
// distribution on the CPU. Convention (DESIGN.md): direction d maps to u = 0.5 + atan2(d.x, -d.z) / (2 pi),
// v = acos(d.y) / pi, row 0 straight up; rotateDegrees turns the map about +Y (a texel seen along d0 in the
// file is seen along R_y(rotate) d0 in the world). Negative (DWA ringing) and non-finite texels become 0.
//
// Sampling: a piecewise-constant 2D distribution over texels with f = luminance * sin(theta of the row): a
// marginal CDF over rows and a conditional CDF per row. pdf over directions = pdf_uv / (2 pi^2 sin(theta)).
// A constant colour is sampled uniformly over the sphere (pdf 1 / (4 pi)).
//
// GPU layout: radiance as an RGBA32F texture (width x height, row 0 up), float conditionalCdf[height][width + 1],
// float marginalCdf[height + 1], and EnvMapGpuParams (std430).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "scene/Math.h"

namespace ghost {

struct EnvMapGpuParams {
    uint32_t width = 0, height = 0;
    float rotateRadians = 0;
    float integral = 0;      // (1 / (W H)) sum of f: pdf_uv(texel) = f(texel) / integral
    float3 constantRadiance; // used when width == 0
    uint32_t isConstant = 0;
};
static_assert(sizeof(EnvMapGpuParams) == 32, "std430 layout");

class EnvMap {
public:
    struct Sample {
        float3 direction;
        float3 radiance;
        float pdf = 0;  // solid angle
    };

    static EnvMap fromFile(const std::filesystem::path& path, float intensity, float rotateDegrees,
                           const std::string& context = "");
    static EnvMap constant(float3 radiance);
    // From RGBA texels already in memory (row 0 up); used by fromFile and by tests.
    static EnvMap fromTexels(uint32_t width, uint32_t height, std::vector<float> rgba, float intensity, float rotateDegrees);

    bool isConstant() const { return mWidth == 0; }
    uint32_t width() const { return mWidth; }
    uint32_t height() const { return mHeight; }
    const std::vector<float>& texels() const { return mTexels; }  // RGBA, clamped and scaled
    const std::vector<float>& conditionalCdf() const { return mConditionalCdf; }
    const std::vector<float>& marginalCdf() const { return mMarginalCdf; }
    EnvMapGpuParams gpuParams() const;

    // Radiance arriving from direction d (nearest texel: the same piecewise-constant function that is sampled).
    float3 eval(float3 d) const;
    Sample sample(float2 u) const;
    float pdf(float3 d) const;
    // Integral of luminance over the sphere (for the light list's environment power) and the mean radiance.
    float luminanceIntegral() const { return mLuminanceIntegral; }
    float3 averageRadiance() const { return mAverage; }

    // Direction <-> map coordinates in the file's frame (no rotation).
    static float2 directionToUv(float3 d);
    static float3 uvToDirection(float2 uv);

private:
    float3 toMap(float3 worldDir) const;
    float3 toWorld(float3 mapDir) const;
    void buildDistribution();

    uint32_t mWidth = 0, mHeight = 0;
    std::vector<float> mTexels;
    float mRotate = 0;  // radians
    float3 mConstant;
    std::vector<float> mFunc;            // f per texel
    std::vector<float> mConditionalCdf;  // height * (width + 1)
    std::vector<float> mMarginalCdf;     // height + 1
    std::vector<float> mRowIntegral;     // mean f of each row
    float mIntegral = 0;                 // mean f over all texels
    float mLuminanceIntegral = 0;
    float3 mAverage;
};

}  // namespace ghost
