// CameraLightsGpuTest: primary rays on the GPU (shaders/camera.glsl) equal Camera::primaryRay, and light selection
// and sampling (shaders/lights.glsl) equal LightList::sample / sampleLight / lightPdf for the same uniforms.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "SceneGpuTestUtil.h"

using namespace ghost;
using namespace ghost::test;

class CameraLightsGpu : public GpuTest {};

TEST_F(CameraLightsGpu, PrimaryRaysAndLightSamplesEqualTheCpu) {
    GpuScene& s = gpuScene(shippedScene("street.json"));  // quad lamps, emissive sign triangles, environment
    Camera& cam = s.scene->camera();
    cam.setResolution(96, 64);
    s.gpu->update(s.scene->update(0.0, 0));
    const LightList& lights = s.scene->lights();
    ASSERT_GT(lights.size(), 10u);
    const uint32_t n = 4096;
    std::mt19937 rng(4);
    std::uniform_real_distribution<float> u(0.f, 1.f);
    std::vector<Vec4> in;
    const Bounds3f b = s.scene->bounds();
    for (uint32_t i = 0; i < n; ++i) {
        float3 ref = b.pMin + b.diagonal() * float3{u(rng), u(rng), u(rng)};
        in.push_back({u(rng) * 96.f, u(rng) * 64.f, u(rng), u(rng)});
        in.push_back({ref.x, ref.y, ref.z, u(rng)});
    }
    auto k = sceneTestKernel("CameraLights.comp");
    gpu::ShaderVars vars(k);
    vars["gIn"] = toGpu(in, "in");
    auto out = outputBuffer(n * 4 * sizeof(Vec4), "out");
    vars["gOut"] = out;
    vars["pc"]["count"] = n;
    dispatchWithScene(vars, *s.gpu, n);
    auto res = fromGpu<Vec4>(out, n * 4);

    int rayBad = 0, indexBad = 0, sampleBad = 0, sampled = 0;
    for (uint32_t i = 0; i < n; ++i) {
        const Vec4 &a = in[2 * i], &bq = in[2 * i + 1];
        const Ray ray = cam.primaryRay(a.x, a.y);
        const Vec4& d = res[4 * i];
        if (dot(ray.d, float3{d.x, d.y, d.z}) < 1.f - 1e-6f) ++rayBad;
        float pmf = 0;
        const uint32_t ref = lights.sample(a.z, pmf);
        uint32_t got;
        std::memcpy(&got, &res[4 * i + 1].x, 4);
        if (got != ref || std::fabs(res[4 * i + 1].y - pmf) > 1e-7f || std::fabs(res[4 * i + 1].z - lights.pmf(ref)) > 1e-7f) {
            if (++indexBad < 5) ADD_FAILURE() << "u " << a.z << ": GPU light " << got << ", CPU " << ref;
            continue;
        }
        const PackedLight& l = lights.lights()[ref];
        if (l.type == uint32_t(PackedLightType::Environment)) continue;
        ++sampled;
        const float3 p{bq.x, bq.y, bq.z};
        const LightSample ls = sampleLight(l, p, {a.w, bq.w});
        const Vec4 &s0 = res[4 * i + 2], &s1 = res[4 * i + 3];
        const float scale = std::max(1.f, length(ls.p));
        const bool pOk = length(float3{s0.x, s0.y, s0.z} - ls.p) < 1e-5f * scale;
        const bool pdfOk = std::fabs(s0.w - ls.pdf) <= 1e-3f * ls.pdf + 1e-6f;
        const bool lOk = length(float3{s1.x, s1.y, s1.z} - ls.L) <= 1e-3f * length(ls.L) + 1e-6f;
        const float pdfRef = lightPdf(l, p, ls.p, ls.n);
        const bool lightPdfOk = std::fabs(s1.w - pdfRef) <= 1e-3f * pdfRef + 1e-6f;
        if (!(pOk && pdfOk && lOk && lightPdfOk) && ++sampleBad < 5)
            ADD_FAILURE() << "light " << ref << " (type " << l.type << "): GPU p (" << s0.x << ", " << s0.y << ", " << s0.z
                          << ") pdf " << s0.w << " lightPdf " << s1.w << "; CPU p (" << ls.p.x << ", " << ls.p.y << ", "
                          << ls.p.z << ") pdf " << ls.pdf << " lightPdf " << pdfRef;
    }
    EXPECT_EQ(rayBad, 0) << "primary ray directions differ from Camera::primaryRay";
    EXPECT_EQ(indexBad, 0) << "light selection differs from LightList::sample";
    EXPECT_EQ(sampleBad, 0);
    EXPECT_GT(sampled, int(n / 4));
}
