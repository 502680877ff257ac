// EnvMapTest: the lat-long convention, negative-texel clamping, and importance sampling that matches its pdf
// (chi-square over texel blocks, fixed seed, 99.9% confidence), on the shared sunrise sky.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "TestUtil.h"
#include "core/File.h"
#include "core/Image.h"
#include "scene/EnvMap.h"

using namespace ghost;
using namespace ghost::test;

namespace {

const EnvMap& sunrise(float rotate) {
    static std::map<float, EnvMap> cache;
    auto it = cache.find(rotate);
    if (it == cache.end()) it = cache.emplace(rotate, EnvMap::fromFile(sharedAsset("exr/blender_sunrise_1k_dwab.exr"), 1.f, rotate)).first;
    return it->second;
}

// Wilson-Hilferty approximation of the chi-square critical value for `dof` degrees of freedom at z sigmas.
double chiSquareCritical(double dof, double z) {
    double a = 2.0 / (9.0 * dof);
    return dof * std::pow(1.0 - a + z * std::sqrt(a), 3.0);
}

// Chi-square statistic of `env`'s samples binned into blocks of texels, against probabilities computed from
// `reference.pdf` (pdf_uv is constant per texel, so a texel's probability is pdf(dir) * 2 pi^2 sin(theta) / (W H)).
double chiSquare(const EnvMap& env, const EnvMap& reference, int samples, uint32_t seed, int& dof) {
    const uint32_t W = reference.width(), H = reference.height(), bw = 16, bh = 16, BX = W / bw, BY = H / bh;
    std::vector<double> expected(BX * BY, 0.0);
    for (uint32_t y = 0; y < H; ++y)
        for (uint32_t x = 0; x < W; ++x) {
            float2 uv{(x + 0.5f) / W, (y + 0.5f) / H};
            // The reference is unrotated, so texel (x, y) is seen along uvToDirection(uv).
            const float3 d = EnvMap::uvToDirection(uv);
            expected[(y / bh) * BX + x / bw] += reference.pdf(d) * 2.0 * kPi * kPi * std::sin(kPi * uv.y) / (double(W) * H);
        }
    std::vector<double> observed(BX * BY, 0.0);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.f, 1.f);
    for (int i = 0; i < samples; ++i) {
        EnvMap::Sample s = env.sample({u(rng), u(rng)});
        float2 uv = EnvMap::directionToUv(s.direction);
        uint32_t x = std::min(uint32_t(uv.x * W), W - 1), y = std::min(uint32_t(uv.y * H), H - 1);
        observed[(y / bh) * BX + x / bw] += 1;
    }
    // Pool bins with fewer than 5 expected samples.
    double chi2 = 0, pooledE = 0, pooledO = 0;
    dof = -1;
    for (size_t b = 0; b < expected.size(); ++b) {
        double e = expected[b] * samples;
        if (e < 5) {
            pooledE += e, pooledO += observed[b];
            continue;
        }
        chi2 += (observed[b] - e) * (observed[b] - e) / e;
        ++dof;
    }
    if (pooledE > 0) chi2 += (pooledO - pooledE) * (pooledO - pooledE) / std::max(pooledE, 1.0), ++dof;
    return chi2;
}

}  // namespace

TEST(EnvMap, LatLongConvention) {
    float2 uv = EnvMap::directionToUv({0, 0, -1});
    EXPECT_NEAR(uv.x, 0.5f, 1e-6f);
    EXPECT_NEAR(uv.y, 0.5f, 1e-6f);
    EXPECT_NEAR(EnvMap::directionToUv({1, 0, 0}).x, 0.75f, 1e-6f);
    EXPECT_NEAR(EnvMap::directionToUv({-1, 0, 0}).x, 0.25f, 1e-6f);
    EXPECT_NEAR(EnvMap::directionToUv({0, 1, 0}).y, 0.f, 1e-6f);   // row 0 is straight up
    EXPECT_NEAR(EnvMap::directionToUv({0, -1, 0}).y, 1.f, 1e-6f);
    for (float2 q : {float2{0.1f, 0.3f}, float2{0.8f, 0.7f}, float2{0.55f, 0.05f}}) {
        float2 back = EnvMap::directionToUv(EnvMap::uvToDirection(q));
        EXPECT_NEAR(back.x, q.x, 1e-5f);
        EXPECT_NEAR(back.y, q.y, 1e-5f);
    }
}

TEST(EnvMap, NegativeTexelsAreClamped) {
    Image raw = readExr(sharedAsset("exr/blender_sunrise_1k_dwab.exr"));
    size_t negative = 0;
    for (size_t i = 0; i < raw.rgba.size(); ++i) negative += (i & 3) != 3 && raw.rgba[i] < 0.f;
    EXPECT_GT(negative, 0u) << "the DWAB file has ringing below zero";
    const EnvMap& env = sunrise(0.f);
    EXPECT_EQ(env.width(), 1024u);
    EXPECT_EQ(env.height(), 512u);
    float peak = 0;
    for (float v : env.texels()) {
        ASSERT_GE(v, 0.f);
        peak = std::max(peak, v);
    }
    EXPECT_GT(peak, 30000.f);  // the sun
    EXPECT_EQ(env.marginalCdf().size(), 513u);
    EXPECT_EQ(env.conditionalCdf().size(), 512u * 1025u);
}

TEST(EnvMap, RotationTurnsTheMapAboutY) {
    const EnvMap& a = sunrise(0.f);
    const EnvMap& b = sunrise(90.f);
    // A direction d0 in the file appears along R_y(90) d0 = (z, y, -x) in the rotated map.
    std::mt19937 rng(4);
    std::uniform_real_distribution<float> u(0.f, 1.f);
    for (int i = 0; i < 1000; ++i) {
        float3 d0 = EnvMap::uvToDirection({(std::floor(u(rng) * 1024) + 0.5f) / 1024, (std::floor(u(rng) * 512) + 0.5f) / 512});
        float3 d1{d0.z, d0.y, -d0.x};
        EXPECT_EQ(a.eval(d0), b.eval(d1));
        EXPECT_NEAR(a.pdf(d0), b.pdf(d1), 1e-3f * a.pdf(d0));
    }
}

TEST(EnvMap, SampleReturnsItsPdfAndRadiance) {
    const EnvMap& env = sunrise(30.f);
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(0.f, 1.f);
    for (int i = 0; i < 20000; ++i) {
        EnvMap::Sample s = env.sample({u(rng), u(rng)});
        ASSERT_NEAR(length(s.direction), 1.f, 1e-4f);
        if (s.pdf == 0.f) continue;
        EXPECT_NEAR(env.pdf(s.direction), s.pdf, 2e-3f * s.pdf);
        EXPECT_EQ(env.eval(s.direction), s.radiance);
    }
}

TEST(EnvMap, PdfIntegratesToOneAndFollowsLuminance) {
    const EnvMap& env = sunrise(0.f);
    const uint32_t W = env.width(), H = env.height();
    double integral = 0, ratio = 0;
    int checked = 0;
    for (uint32_t y = 0; y < H; ++y)
        for (uint32_t x = 0; x < W; ++x) {
            const float2 uv{(x + 0.5f) / W, (y + 0.5f) / H};
            const double pdfUv = env.pdf(EnvMap::uvToDirection(uv)) * 2.0 * kPi * kPi * std::sin(kPi * uv.y);
            integral += pdfUv / (double(W) * H);
            // pdf_uv is proportional to luminance x sin(theta): the same ratio on every texel.
            const float* t = &env.texels()[(size_t(y) * W + x) * 4];
            const double f = luminance({t[0], t[1], t[2]}) * std::sin(kPi * uv.y);
            if (f < 1e-3) continue;
            if (ratio == 0) ratio = pdfUv / f;
            EXPECT_NEAR(pdfUv / f, ratio, 1e-3 * ratio);
            ++checked;
        }
    EXPECT_GT(checked, 100000);
    EXPECT_NEAR(integral, 1.0, 1e-4);
}

TEST(EnvMap, ChiSquareSamplingMatchesPdf) {
    const EnvMap& env = sunrise(0.f);
    int dof = 0;
    double chi2 = chiSquare(env, env, 1000000, 42, dof);
    const double critical = chiSquareCritical(dof, 3.09);  // 99.9% one-sided
    EXPECT_GT(dof, 200);
    EXPECT_LT(chi2, critical) << "dof " << dof;
    // The test has power: samples of a map turned by 10 degrees fail against the unturned pdf.
    double wrong = chiSquare(sunrise(10.f), env, 1000000, 42, dof);
    EXPECT_GT(wrong, 10 * chiSquareCritical(dof, 3.09));
}

TEST(EnvMap, ConstantColourIsUniform) {
    EnvMap env = EnvMap::constant({0.5f, 1.f, 2.f});
    EXPECT_TRUE(env.isConstant());
    EnvMap::Sample s = env.sample({0.3f, 0.7f});
    EXPECT_NEAR(s.pdf, 1.f / (4.f * kPi), 1e-7f);
    EXPECT_EQ(env.eval({0, 1, 0}), (float3{0.5f, 1.f, 2.f}));
    EXPECT_NEAR(env.luminanceIntegral(), 4.f * kPi * luminance({0.5f, 1.f, 2.f}), 1e-4f);
}

TEST(EnvMap, CorruptExrIsAClearError) {
    auto dir = tempDir("exr");
    std::vector<uint8_t> bytes = readBinaryFile(sharedAsset("exr/blender_sunrise_1k_dwab.exr"));
    writeBinaryFileAtomic(dir / "truncated.exr", bytes.data(), bytes.size() / 3);
    writeTextFile(dir / "text.exr", "not an exr");
    for (const char* name : {"truncated.exr", "text.exr"}) {
        std::string e = errorOf([&] { EnvMap::fromFile(dir / name, 1.f, 0.f, "scene 's.json'"); });
        EXPECT_CONTAINS(e, "scene 's.json': environment: EXR '" + (dir / name).string() + "'");
    }
    EXPECT_CONTAINS(errorOf([&] { EnvMap::fromFile(dir / "missing.exr", 1.f, 0.f); }), "file not found");
}
