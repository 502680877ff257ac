// LightsTest: light packing, the power CDF, and per-light sampling against analytic solid angles and pdfs.
#include <gtest/gtest.h>

#include <random>

#include "TestUtil.h"
#include "scene/Lights.h"

using namespace ghost;
using namespace ghost::test;

namespace {

LightDesc quad(float3 center, float3 u, float3 v, float3 L) {
    LightDesc d;
    d.type = LightType::Quad;
    d.position = center, d.u = u, d.v = v, d.emission = L;
    return d;
}

// Van Oosterom-Strackee solid angle of a triangle seen from the origin.
float triangleSolidAngle(float3 a, float3 b, float3 c) {
    float la = length(a), lb = length(b), lc = length(c);
    float num = std::abs(dot(a, cross(b, c)));
    float den = la * lb * lc + dot(a, b) * lc + dot(a, c) * lb + dot(b, c) * la;
    float w = 2.f * std::atan2(num, den);
    return w < 0 ? w + 2.f * kPi : w;
}

}  // namespace

TEST(Lights, PowerCdfAndPmf) {
    LightDesc point;
    point.type = LightType::Point;
    point.position = {0, 3, 0};
    point.emission = {2, 2, 2};
    LightDesc spot;
    spot.type = LightType::Spot;
    spot.position = {0, 3, 0};
    spot.direction = {0, -1, 0};
    spot.coneAngle = 60, spot.falloffAngle = 60;
    spot.emission = {1, 1, 1};
    std::vector<LightDesc> descs = {quad({0, 2, 0}, {2, 0, 0}, {0, 0, 1}, {1, 1, 1}), point, spot};
    LightList list = LightList::build(descs, TriangleMesh{}, 5.f, {0.5f, 0.5f, 0.5f});
    ASSERT_EQ(list.size(), 4u);
    EXPECT_EQ(list.environmentIndex(), 3u);
    const float quadPower = kPi * 2.f, pointPower = 4.f * kPi * 2.f, spotPower = 2.f * kPi * (1.f - 0.5f), envPower = 5.f;
    const float total = quadPower + pointPower + spotPower + envPower;
    EXPECT_NEAR(list.totalPower(), total, 1e-3f);
    EXPECT_NEAR(list.pmf(0), quadPower / total, 1e-6f);
    EXPECT_NEAR(list.pmf(1), pointPower / total, 1e-6f);
    EXPECT_NEAR(list.pmf(2), spotPower / total, 1e-6f);
    EXPECT_NEAR(list.pmf(3), envPower / total, 1e-6f);
    EXPECT_EQ(list.cdf().front(), 0.f);
    EXPECT_EQ(list.cdf().back(), 1.f);

    // Sampled frequencies follow the pmf (chi-square, 3 degrees of freedom, 99.9% critical value 16.27).
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(0.f, 1.f);
    const int N = 200000;
    std::vector<int> counts(4, 0);
    for (int i = 0; i < N; ++i) {
        float pmf;
        uint32_t k = list.sample(u(rng), pmf);
        EXPECT_EQ(pmf, list.pmf(k));
        counts[k]++;
    }
    double chi2 = 0;
    for (uint32_t k = 0; k < 4; ++k) {
        double e = N * list.pmf(k);
        chi2 += (counts[k] - e) * (counts[k] - e) / e;
    }
    EXPECT_LT(chi2, 16.27);
}

TEST(Lights, SpotPowerMatchesIntegratedIntensity) {
    LightDesc spot;
    spot.type = LightType::Spot;
    spot.direction = {0, 0, 1};
    spot.coneAngle = 40, spot.falloffAngle = 20;
    spot.emission = {3, 3, 3};
    LightList list = LightList::build({spot}, TriangleMesh{});
    // Integrate I(w) over the sphere by sampling a ring of directions from a point at distance 1.
    double integral = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
        float cosTheta = 1.f - 2.f * (float(i) + 0.5f) / float(n), sinTheta = std::sqrt(1 - cosTheta * cosTheta);
        float3 ref{sinTheta, 0, cosTheta};  // the light looks at this point along +z
        LightSample s = sampleLight(list.lights()[0], ref, {0.5f, 0.5f});
        integral += luminance(s.L) * 4.0 * kPi / n;  // distance 1: L = I
    }
    // pbrt-v4's closed form: the smoothstep averages 1/2 over cos(theta), so they agree closely.
    EXPECT_NEAR(list.lights()[0].power, integral, 0.005 * integral);
}

TEST(Lights, AreaSamplingMatchesSolidAngle) {
    std::mt19937 rng(17);
    std::uniform_real_distribution<float> u(0.f, 1.f);
    // A 1x1 quad facing down at height 1 above the reference point: solid angle 4 asin(1/5).
    LightList list = LightList::build({quad({0, 1, 0}, {1, 0, 0}, {0, 0, 1}, {1, 1, 1})}, TriangleMesh{});
    const PackedLight& q = list.lights()[0];
    EXPECT_NEAR(normalize(cross(q.e1, q.e2)).y, -1.f, 1e-6f);
    double estimate = 0;
    const int N = 100000;
    for (int i = 0; i < N; ++i) {
        LightSample s = sampleLight(q, {0, 0, 0}, {u(rng), u(rng)});
        ASSERT_GT(s.pdf, 0.f);
        EXPECT_EQ(s.L, (float3{1, 1, 1}));
        EXPECT_NEAR(lightPdf(q, {0, 0, 0}, s.p, s.n), s.pdf, 1e-4f * s.pdf);
        estimate += 1.0 / s.pdf / N;
    }
    EXPECT_NEAR(estimate, 4.0 * std::asin(0.2), 2e-3);
    // Seen from above, a one-sided quad is black.
    EXPECT_EQ(sampleLight(q, {0, 2, 0}, {0.3f, 0.3f}).L, (float3{0, 0, 0}));

    // Emissive triangles of the Cornell box; the same estimator gives each triangle's solid angle.
    TriangleMesh cornell = loadGltf(sharedAsset("gltf/cornell_box_007renderer/cornell_box.gltf"));
    LightList cl = LightList::build({}, cornell);
    ASSERT_EQ(cl.size(), 2u);
    const float3 ref{0.1f, -0.5f, -10.f};
    for (uint32_t i = 0; i < 2; ++i) {
        const PackedLight& t = cl.lights()[i];
        EXPECT_EQ(t.type, uint32_t(PackedLightType::Triangle));
        EXPECT_EQ(cl.triangleLight()[t.triangle], i);
        EXPECT_NEAR(t.emission.x, 17.f, 1e-4f);
        double est = 0;
        for (int k = 0; k < N; ++k) est += 1.0 / sampleLight(t, ref, {u(rng), u(rng)}).pdf / N;
        EXPECT_NEAR(est, triangleSolidAngle(t.position - ref, t.position + t.e1 - ref, t.position + t.e2 - ref), 2e-3 * est + 1e-5);
    }
    size_t nonEmissive = 0;
    for (uint32_t v : cl.triangleLight()) nonEmissive += v == ~0u;
    EXPECT_EQ(nonEmissive, 30u);
}
