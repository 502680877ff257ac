// BlackbodyTest: the documented temperature-to-radiance scale.
#include <gtest/gtest.h>

#include "scene/Blackbody.h"

using namespace ghost;

TEST(Blackbody, NormalizedToLuminanceOneAtTheReference) {
    EXPECT_NEAR(luminance(blackbodyRadiance(kBlackbodyReferenceKelvin)), 1.f, 0.02f);
    EXPECT_EQ(luminance(blackbodyRadiance(300.f)), 0.f);
}

TEST(Blackbody, BrighterAndBluerWhenHotter) {
    float previous = 0.f;
    for (float T = 800.f; T <= 12000.f; T += 200.f) {
        float y = luminance(blackbodyRadiance(T));
        EXPECT_GT(y, previous) << T;
        previous = y;
    }
    float3 warm = blackbodyRadiance(1500.f), hot = blackbodyRadiance(12000.f);
    EXPECT_GT(warm.x, 5.f * warm.z);  // a 1500 K flame is red-orange
    EXPECT_GT(hot.z, hot.x);          // 12000 K is bluish
    float3 d65 = blackbodyRadiance(6500.f);
    EXPECT_NEAR(d65.x / d65.y, 1.f, 0.15f);  // near white
    EXPECT_NEAR(d65.z / d65.y, 1.f, 0.15f);
}

TEST(Blackbody, DocumentedRatios) {
    // Blackbody.h quotes these relative luminances; keep the comment true.
    EXPECT_NEAR(luminance(blackbodyRadiance(1000.f)), 0.00035f, 0.00005f);
    EXPECT_NEAR(luminance(blackbodyRadiance(2000.f)), 60.f, 3.f);
    EXPECT_NEAR(luminance(blackbodyRadiance(3000.f)), 3900.f, 150.f);
}

TEST(Blackbody, TableMatchesTheFunction) {
    std::vector<float4> t = blackbodyTable(4000.f, 81);
    ASSERT_EQ(t.size(), 81u);
    float3 c = blackbodyRadiance(2000.f);
    EXPECT_FLOAT_EQ(t[40].x, c.x);
    EXPECT_FLOAT_EQ(t[40].z, c.z);
    EXPECT_EQ(t[0].y, 0.f);
}
