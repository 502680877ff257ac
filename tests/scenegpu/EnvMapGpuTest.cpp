// EnvMapGpuTest: environment-map sampling on the GPU (shaders/envmap.glsl) matches the CPU EnvMap for the same
// uniforms: the same directions, pdfs and radiance, and envPdf of a sampled direction is the pdf it was sampled
// with; eval and pdf agree at random directions. On the sunrise sky, turned and not, and on a constant colour.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "SceneGpuTestUtil.h"

using namespace ghost;
using namespace ghost::test;

namespace {

void expectEnvMatchesCpu(GpuScene& s, uint32_t count, uint32_t seed) {
    const EnvMap* env = s.scene->environment();
    ASSERT_NE(env, nullptr);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.f, 1.f);
    std::vector<float2> us;
    std::vector<Vec4> dirs;
    for (uint32_t i = 0; i < count; ++i) {
        us.push_back({u(rng), u(rng)});
        const float z = 1.f - 2.f * u(rng), r = std::sqrt(std::max(0.f, 1.f - z * z)), phi = 2.f * kPi * u(rng);
        dirs.push_back({r * std::cos(phi), z, r * std::sin(phi), 0});
    }
    auto k = sceneTestKernel("EnvSample.comp");
    gpu::ShaderVars vars(k);
    vars["gUs"] = toGpu(us, "us");
    vars["gDirs"] = toGpu(dirs, "dirs");
    auto out = outputBuffer(count * 4 * sizeof(Vec4), "env");
    vars["gOut"] = out;
    vars["pc"]["count"] = count;
    dispatchWithScene(vars, *s.gpu, count);
    auto res = fromGpu<Vec4>(out, count * 4);

    auto rel = [](float a, float b) { return std::fabs(a - b) / std::max(std::fabs(b), 1e-12f); };
    int dirMismatch = 0, pdfMismatch = 0, selfMismatch = 0, evalMismatch = 0, cpuPdfMismatch = 0;
    double estimate = 0;  // mean of luminance(L) / pdf: the sphere integral of luminance, if pdf is right
    for (uint32_t i = 0; i < count; ++i) {
        const EnvMap::Sample ref = env->sample(us[i]);
        const Vec4 &a = res[4 * i], &b = res[4 * i + 1], &c = res[4 * i + 2];
        const float3 d{a.x, a.y, a.z};
        if (dot(d, ref.direction) < 1.f - 1e-5f) ++dirMismatch;
        else if (rel(a.w, ref.pdf) > 1e-3f || rel(b.x, ref.radiance.x) > 1e-6f) ++pdfMismatch;
        if (rel(b.w, a.w) > 1e-3f) ++selfMismatch;
        if (a.w > 0) estimate += luminance({b.x, b.y, b.z}) / a.w;
        const float3 q{dirs[i].x, dirs[i].y, dirs[i].z};
        const float3 e = env->eval(q);
        if (rel(c.x, e.x) > 1e-6f || rel(c.y, e.y) > 1e-6f || rel(c.z, e.z) > 1e-6f) ++evalMismatch;
        if (rel(c.w, env->pdf(q)) > 1e-3f) ++cpuPdfMismatch;
    }
    estimate /= count;
    // Texel-boundary cases may round to the neighbouring texel on one side: allow a few in a thousand.
    const int allowed = env->isConstant() ? 0 : int(count / 250);
    EXPECT_LE(dirMismatch, allowed) << "sampled directions differ from the CPU's";
    EXPECT_LE(pdfMismatch, allowed) << "sample pdf or radiance differs from the CPU's";
    EXPECT_LE(selfMismatch, allowed) << "envPdf(sampled direction) differs from the sample's pdf";
    EXPECT_LE(evalMismatch, allowed) << "envEval differs from EnvMap::eval";
    EXPECT_LE(cpuPdfMismatch, allowed) << "envPdf differs from EnvMap::pdf";
    EXPECT_NEAR(estimate, env->luminanceIntegral(), 0.05 * env->luminanceIntegral())
        << "importance-sampled estimate of the luminance integral";
}

}  // namespace

class EnvMapGpu : public GpuTest {};

TEST_F(EnvMapGpu, SunriseSkySamplingMatchesTheCpu) { expectEnvMatchesCpu(gpuScene(shippedScene("cloud.json")), 8192, 7); }

TEST_F(EnvMapGpu, RotatedSunriseSkySamplingMatchesTheCpu) {
    auto file = writeSceneFile("sky90.json", R"({"environment": {"file": "${SHARED}/assets/exr/blender_sunrise_1k_dwab.exr",
        "intensity": 2.0, "rotateDegrees": 90}})");
    expectEnvMatchesCpu(gpuScene(file), 8192, 8);
}

TEST_F(EnvMapGpu, ConstantColourIsUniformOverTheSphere) {
    expectEnvMatchesCpu(gpuScene(shippedScene("default.json")), 1024, 9);
}
