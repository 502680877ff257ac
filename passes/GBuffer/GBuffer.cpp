#include "GBuffer.h"

#include <algorithm>
#include <cstring>

#include "scene/SceneGpu.h"

namespace ghost::passes {

namespace {
const char* kPosW = "posW";
const char* kNormalW = "normW";
const char* kFaceNormalW = "faceNormalW";
const char* kViewW = "viewW";
const char* kMaterialId = "materialId";
const char* kMotion = "motion";
const char* kJitter = "jitter";
const char* kBackground = "background";
const char* kBackgroundCache = "backgroundCache";
const char* kKeepStill = "keepStill";
}  // namespace

GBuffer::GBuffer(gpu::DevicePtr device, const Properties& props) : RenderPass(std::move(device)) {
    mProperties.add(kJitter, mJitter, "offset primary rays by the camera's sub-pixel jitter (Halton 2,3)");
    mProperties.add(kBackground, mBackground, {"density", "bounds"},
                    "which misses are background (posW.w = -1; other misses -2): density: the rays through the "
                    "pixel's centre and corners meet no surface and no non-zero density, so every path there sees "
                    "the environment alone and Ghost ReSTIR's reuse leaves the pixel as it is; bounds: the centre's "
                    "ray misses every volume's bounds (empty space inside a volume's box is then reused like the "
                    "medium)");
    mProperties.add(kBackgroundCache, mBackgroundCache,
                    "background density: keep the test's answers and reuse them in frames where the camera, the output "
                    "size and the volumes are as in the frame they were traced in (the outputs are the same; off: "
                    "trace the test every frame)");
    mProperties.add(kKeepStill, mKeepStill,
                    "without jitter: in a frame where the camera, last frame's camera, the output size, the triangles "
                    "and the volumes are as when the pass last ran, dispatch nothing and keep its outputs (the same "
                    "images; the outputs are then persistent, never sharing memory with other passes' resources)");
    mProperties.read(props);
}

void GBuffer::compile(const graph::CompileData&) {
    mKeptValid = false;
    mKernel = kernelFor("GBuffer.comp", sceneKernelDefines(mScene));
}

graph::RenderPassReflection GBuffer::reflect(const graph::CompileData&) const {
    graph::RenderPassReflection r;
    // keepStill: a frame that dispatches nothing shows what the last one wrote, so nothing else may write there.
    const uint32_t flags = keepsStill() ? graph::Field::Persistent : graph::Field::None;
    r.addOutput(kPosW, "world position, w = hit distance (-1: background miss, -2: another miss)").texture2D().format(gpu::Format::RGBA32Float).flags(flags);
    r.addOutput(kNormalW, "shading normal").texture2D().format(gpu::Format::RGBA32Float).flags(flags);
    r.addOutput(kFaceNormalW, "geometric normal").texture2D().format(gpu::Format::RGBA32Float).flags(flags);
    r.addOutput(kViewW, "direction toward the camera").texture2D().format(gpu::Format::RGBA32Float).flags(flags);
    r.addOutput(kMaterialId, "material index, 0xffffffff on a miss").texture2D().format(gpu::Format::R32Uint).flags(flags);
    r.addOutput(kMotion, "previous minus current pixel position").texture2D().format(gpu::Format::RG32Float).flags(flags);
    return r;
}

void GBuffer::execute(graph::RenderContext& ctx, const graph::RenderData& data) {
    SceneGpu& sceneGpu = requireSceneGpu(mScene, name(), type());
    gpu::ShaderVars vars(mKernel);
    sceneGpu.bind(vars);
    vars["gPosW"] = data.texture(kPosW);
    vars["gNormalW"] = data.texture(kNormalW);
    vars["gFaceNormalW"] = data.texture(kFaceNormalW);
    vars["gViewW"] = data.texture(kViewW);
    vars["gMaterialId"] = data.texture(kMaterialId);
    vars["gMotion"] = data.texture(kMotion);
    vars["pc"]["jitter"] = mJitter ? 1u : 0u;
    const bool density = mBackground == "density";
    vars["pc"]["densityBackground"] = density ? 1u : 0u;

    // The background cache (GBuffer.h): reused only where this frame's rays and volumes are the record's.
    const gpu::TexturePtr& posW = data.texture(kPosW);
    const uint32_t width = posW->width(), height = posW->height();
    const CameraGpuData& cam = sceneGpu.params().camera;
    BackgroundRecord now;
    now.camera = {cam.position.x, cam.position.y, cam.position.z, cam.right.x, cam.right.y, cam.right.z,
                  cam.up.x, cam.up.y, cam.up.z, cam.forward.x, cam.forward.y, cam.forward.z,
                  cam.tanHalfFovY, cam.aspect, cam.resolution.x, cam.resolution.y};
    now.width = width, now.height = height, now.scene = sceneGpu.id(), now.volumes = sceneGpu.volumeGeneration();
    // keepStill: the outputs of the last run stand when the motion vectors would be the same too.
    std::array<float, 16> prevViewProj;
    static_assert(sizeof(prevViewProj) == sizeof(cam.prevViewProj));
    std::memcpy(prevViewProj.data(), &cam.prevViewProj, sizeof(prevViewProj));
    const bool keep = keepsStill();
    if (keep && mKeptValid && mKeptRecord == now && mKeptPrevViewProj == prevViewProj) {
        ++mFrames, ++mReusedFrames, ++mKeptFrames;
        return;
    }
    mKeptRecord = now, mKeptPrevViewProj = prevViewProj, mKeptValid = keep;
    const bool cache = density && mBackgroundCache && !mJitter;
    // The kernel binds the buffer either way; it holds answers only while caching.
    const uint64_t bytes = cache ? std::max<uint64_t>(16, uint64_t(width) * height * 4) : 16;
    if (!mBackgroundFlags || mBackgroundFlags->size() != bytes) {
        mBackgroundFlags = mDevice->createBuffer({bytes, gpu::MemoryType::DeviceLocal, "GBuffer.backgroundFlags"});
        mRecordValid = false;
    }
    const bool reuse = cache && mRecordValid && mRecord == now;
    vars["gBackgroundFlags"] = mBackgroundFlags;
    vars["pc"]["backgroundCache"] = reuse ? 2u : cache ? 1u : 0u;
    dispatchOverOutput(ctx, data, vars);
    mRecord = now;
    mRecordValid = cache;
    ++mFrames;
    if (reuse) ++mReusedFrames;
}

std::map<std::string, double> GBuffer::metrics() {
    return {{"frames", double(mFrames.load())},
            {"backgroundReusedFrames", double(mReusedFrames.load())},
            {"keptFrames", double(mKeptFrames.load())}};
}

}  // namespace ghost::passes
