// ghost-info: prints the Vulkan devices and the one this framework would choose, and with --self-check runs a
// small compute kernel, checks it against the same formula on the CPU and writes the image (EXR and PNG).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/Cli.h"
#include "core/Error.h"
#include "core/Image.h"
#include "core/Log.h"
#include "gpu/Gpu.h"

using namespace ghost;
namespace fs = std::filesystem;

namespace {

struct V3 {
    float x, y, z;
};
V3 operator*(float s, V3 v) { return {s * v.x, s * v.y, s * v.z}; }
V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
float dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 normalize(V3 v) { return (1.f / std::sqrt(dot(v, v))) * v; }
V3 mix(V3 a, V3 b, float t) { return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.z + (b.z - a.z) * t}; }

// The CPU twin of SelfCheck.comp's shade().
V3 shade(float u, float v) {
    V3 dir = normalize({u, -v, -1.5f});
    V3 sky = mix({0.9f, 0.95f, 1.f}, {0.25f, 0.45f, 0.85f}, std::clamp(dir.y * 0.5f + 0.5f, 0.f, 1.f));
    V3 c{0.f, 0.f, -4.f};
    float b = dot(dir, c);
    float disc = b * b - dot(c, c) + 1.f;
    if (disc < 0.f) return sky;
    float t = b - std::sqrt(disc);
    V3 n = normalize(t * dir - c);
    float diffuse = std::max(dot(n, normalize({0.6f, 0.8f, 0.4f})), 0.f);
    return (0.1f + 0.9f * diffuse) * V3{0.9f, 0.35f, 0.2f};
}

int selfCheck(gpu::DevicePtr device, const fs::path& out, Resolution res) {
    auto pipeline = gpu::ComputePipeline::create(device, {fs::path(GHOST_SOURCE_DIR) / "framework/app/SelfCheck.comp"});
    gpu::TextureDesc td;
    td.width = res.width;
    td.height = res.height;
    td.format = gpu::Format::RGBA32Float;
    td.name = "selfcheck";
    auto image = device->createTexture(td);
    gpu::ShaderVars vars(pipeline);
    vars["gOutput"] = image;
    uint32_t size[2] = {res.width, res.height};
    vars["pc"]["size"] = size;
    auto cmd = device->createCommandList("selfcheck");
    cmd->dispatchThreads(vars, res.width, res.height);
    device->submitAndWait(*cmd);
    auto bytes = device->readback(*image);

    Image img(res.width, res.height);
    std::memcpy(img.rgba.data(), bytes.data(), bytes.size());
    double maxError = 0;
    for (uint32_t y = 0; y < res.height; ++y)
        for (uint32_t x = 0; x < res.width; ++x) {
            float u = (x + 0.5f) / res.width * 2.f - 1.f, v = (y + 0.5f) / res.height * 2.f - 1.f;
            u *= float(res.width) / float(res.height);
            V3 ref = shade(u, v);
            const float* p = img.pixel(x, y);
            maxError = std::max({maxError, double(std::abs(p[0] - ref.x)), double(std::abs(p[1] - ref.y)),
                                 double(std::abs(p[2] - ref.z))});
        }
    writeExr(out.string() + ".exr", img);
    Image preview = img;
    for (size_t i = 0; i < preview.rgba.size(); ++i)
        if (i % 4 != 3) preview.rgba[i] = linearToSrgb(preview.rgba[i]);
    writePng(out.string() + ".png", preview);
    const bool ok = maxError < 1e-4;
    std::printf("self-check: %ux%u compute dispatch vs CPU reference: max abs error %.2e -> %s\n", res.width,
                res.height, maxError, ok ? "PASS" : "FAIL");
    std::printf("self-check: wrote %s.exr and %s.png\n", out.string().c_str(), out.string().c_str());
    if (device->validationEnabled() && device->validationMessageCount() > 0) {
        std::printf("self-check: %llu validation messages -> FAIL\n",
                    static_cast<unsigned long long>(device->validationMessageCount()));
        return 1;
    }
    return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        std::string deviceName, selfCheckOut;
        bool validation = false;
        Resolution res{256, 256};
        Cli cli("ghost-info", "Lists the Vulkan devices, names the one chosen, and optionally runs a compute self-check.");
        cli.option("--device", deviceName, "NAME", "pick the device whose name contains NAME (or GHOST_DEVICE)")
            .flag("--validation", validation, "enable the Vulkan validation layers")
            .option("--self-check", selfCheckOut, "PATH", "run the self-check and write PATH.exr and PATH.png")
            .option("--res", res, "WxH", "self-check image size (default 256x256)");
        if (!cli.parse(argc, argv)) return 0;
        std::printf("Vulkan devices:\n");
        for (const auto& d : gpu::Device::listDevices()) std::printf("  %s\n", d.c_str());
        gpu::DeviceDesc desc;
        desc.nameFilter = deviceName;
        desc.validation = validation;
        desc.quiet = true;
        auto device = gpu::Device::create(desc);
        std::printf("chosen: %s%s\n", device->info().summary().c_str(), validation ? " (validation on)" : "");
        std::printf("shader compiler: %s\n", gpu::ShaderCompiler::versionString().c_str());
        if (!selfCheckOut.empty()) return selfCheck(device, selfCheckOut, res);
        return 0;
    } catch (const Error& e) {
        std::fprintf(stderr, "ghost-info: %s\n", e.what());
        return 1;
    }
}
