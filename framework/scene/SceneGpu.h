// SceneGpu: a Scene on the GPU. Uploads every part of a loaded ghost::Scene into storage buffers (one per NanoVDB
// grid, the packed majorant grids, the volumes, BVH nodes and triangles, vertices, indices, material ids and
// materials, lights with their power CDF and triangle map, the environment texture and its CDFs, a blackbody
// table) and binds them by name to any kernel that includes shaders/scene/SceneBindings.glsl (descriptor set 1).
// Per-frame constants (camera, environment parameters, counts) go in a uniform block set at bind time, so a
// camera change never writes memory an in-flight frame reads. Animated volumes get fresh buffers when their frame
// changes (uploaded on a command list of this object, without waiting); frames in flight keep the old ones alive.
//
//   auto& gpu = SceneGpu::attach(device, *scene);    // uploads; passes find it as scene->gpu()
//   per frame: gpu.update(scene->update(time, frame));
//   in a pass: scene->gpu()->bind(vars);             // only the scene variables the kernel declares
//   last frame's volumes: scene->gpu()->bindPrevious(vars) (what the frame before the last update rendered with)
//
// A grid (or any scene buffer) larger than the device's maxStorageBufferRange is refused with a message naming
// the scene file, the volume, the grid and the limit.
#pragma once

#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "gpu/Gpu.h"
#include "scene/Scene.h"

namespace ghost {

// Grid slots in shaders/scene/SceneBindings.glsl (SCENE_MAX_GRIDS).
constexpr uint32_t kSceneMaxGrids = 6;
constexpr uint32_t kSceneNoGrid = ~0u;
// Blackbody lookup table (shaders/volume/Volume.glsl blackbodyRadiance): entries at kelvin = max * i / (count - 1).
constexpr float kSceneBlackbodyMaxKelvin = 16000.f;
constexpr uint32_t kSceneBlackbodyEntries = 4096;

// One volume for the GPU (std430, 224 bytes): shaders/scene/SceneTypes.glsl SceneVolume.
struct alignas(16) SceneVolumeGpu {
    VolumeGpuParams params;
    float4x4 emissionWorldToIndex;  // emission / temperature grid world -> index, column-major
    uint32_t densityGrid = kSceneNoGrid, emissionGrid = kSceneNoGrid, temperatureGrid = kSceneNoGrid;
    uint32_t majorantOffset = 0;  // word offset of the volume's MajorantGridHeader in the majorant buffer
};
static_assert(sizeof(SceneVolumeGpu) == 224, "std430 layout");

// The uniform block member gScene (std140, 576 bytes): shaders/scene/SceneTypes.glsl SceneParams.
struct alignas(16) SceneGpuParams {
    CameraGpuData camera;
    EnvMapGpuParams env;
    uint32_t volumeCount = 0, lightCount = 0, triangleCount = 0, environmentLight = ~0u;
    float3 boundsMin;
    float blackbodyMaxKelvin = kSceneBlackbodyMaxKelvin;
    float3 boundsMax;
    uint32_t blackbodyCount = kSceneBlackbodyEntries;
    float3 envAverage;
    uint32_t frame = 0;
    // Quad lights come first in the light list (scene-file lights before emissive triangles): the entries
    // [0, quadLightCount) hold every quad, so intersection tests scan only those.
    uint32_t quadLightCount = 0, pad0 = 0, pad1 = 0, pad2 = 0;
};
static_assert(sizeof(SceneGpuParams) == 576, "std140 layout");

// Time and size of one upload, for load reports and the benchmark.
struct SceneUploadRecord {
    std::string what;  // "grid 'density' (volume 'cloud')", "BVH", ...
    uint64_t bytes = 0;
    double ms = 0;     // host-to-device copy, waited for (initial upload only)
};

class SceneGpu {
public:
    // Uploads everything and waits for the copies. The scene must outlive this object.
    static std::shared_ptr<SceneGpu> create(gpu::DevicePtr device, const Scene& scene);
    // create() and Scene::setGpu(), so passes reach it through the Scene* the graph gives them.
    static SceneGpu& attach(gpu::DevicePtr device, Scene& scene);
    ~SceneGpu();
    SceneGpu(const SceneGpu&) = delete;
    SceneGpu& operator=(const SceneGpu&) = delete;

    // Applies what Scene::update reported: new camera constants, and new grid/majorant/volume buffers for the
    // volumes whose frame changed (recorded and submitted here, not waited for).
    void update(const SceneChanges& changes);

    // Binds every scene variable the kernel declares (SceneBindings.glsl names; ShaderVars::has decides). Throws
    // for a kernel built for a kind of scene this one is not (sceneKernelDefines).
    void bind(gpu::ShaderVars& vars) const;
    // The names of the kernels built for this scene's kind (with sceneKernelDefines) that bind() has bound, sorted:
    // which passes run without the code the scene does not need.
    std::vector<std::string> kindKernelsBound() const;
    // As bind(), with the volume records, majorant grids and grids the previous frame rendered with (the state
    // before the last update()): temporal reuse evaluates the previous frame's domain with them. Equal to bind()
    // when the last update changed no volume. The old buffers stay alive for one more frame to serve this.
    void bindPrevious(gpu::ShaderVars& vars) const;
    // Whether the last update() replaced any volume's data (a sequence moved to another frame, an edited medium).
    bool volumesChanged() const { return mVolumesChanged; }
    // Whether this frame's camera differs from the previous frame's (view-projection matrices not bit-equal): a
    // temporal shift is then not the identity.
    bool cameraMoved() const;
    // Something moved since the previous frame (cameraMoved() or volumesChanged()): the one test of a still frame,
    // for every pass that treats one apart (Ghost ReSTIR's temporal identity and history caps, Spatial's still run).
    bool frameMoved() const { return cameraMoved() || volumesChanged(); }
    // Bytes kept alive only for bindPrevious (0 when the last update changed no volume).
    uint64_t previousVolumeBytes() const;
    // A number no other SceneGpu of this process has, and one that grows whenever the volumes' data is uploaded
    // (at creation and at every update that changes a volume): together they say whether two frames rendered the
    // same volumes, for caches a pass keeps across frames (GBuffer's background test).
    uint64_t id() const { return mId; }
    uint64_t volumeGeneration() const { return mVolumeGeneration; }

    const Scene& scene() const { return *mScene; }
    const SceneGpuParams& params() const { return mParams; }
    const std::vector<SceneUploadRecord>& uploads() const { return mUploads; }
    uint64_t totalBytes() const;
    // Buffers by GLSL name (tests and tools); null for an unknown name.
    gpu::BufferPtr buffer(const std::string& glslName) const;
    gpu::BufferPtr gridBuffer(uint32_t slot) const { return slot < kSceneMaxGrids ? mGrids[slot] : nullptr; }
    gpu::TexturePtr environmentTexture() const { return mEnvTexture; }

private:
    SceneGpu(gpu::DevicePtr device, const Scene& scene);
    void uploadStatic();
    void uploadVolumes(bool initial, const std::vector<uint32_t>& changed);
    // A device-local buffer holding `bytes` (at least 16 bytes, so empty arrays stay bindable), filled through
    // `cmd`; throws when it exceeds maxStorageBufferRange, naming `what`.
    gpu::BufferPtr makeBuffer(gpu::CommandList& cmd, const std::string& glslName, const std::string& what,
                              const void* data, uint64_t bytes);
    void record(const std::string& what, uint64_t bytes, double ms);
    std::string context() const;

    gpu::DevicePtr mDevice;
    const Scene* mScene;
    SceneGpuParams mParams;
    std::vector<SceneUploadRecord> mUploads;
    std::unique_ptr<gpu::CommandList> mUploadList;  // per-frame volume uploads

    gpu::BufferPtr mVolumes, mMajorants, mBvhNodes, mBvhTriangles, mVertices, mIndices, mMaterialIds, mMaterials,
        mLights, mLightCdf, mTriangleLights, mEnvCdf, mBlackbody;
    gpu::BufferPtr mGrids[kSceneMaxGrids];
    // The volume buffers of the frame before the last update (bindPrevious).
    gpu::BufferPtr mPrevVolumes, mPrevMajorants, mPrevGrids[kSceneMaxGrids];
    bool mVolumesChanged = false;
    uint64_t mId = 0, mVolumeGeneration = 0;
    gpu::TexturePtr mEnvTexture;
    gpu::SamplerPtr mEnvSampler;
    // Grid slots of each volume (density, emission, temperature), fixed at load.
    struct Slots {
        uint32_t density = kSceneNoGrid, emission = kSceneNoGrid, temperature = kSceneNoGrid;
    };
    std::vector<Slots> mSlots;
    mutable std::mutex mKindMutex;
    mutable std::set<std::string> mKindKernels;  // kindKernelsBound()
};

// The GPU scene a pass renders, or an error naming the pass: "pass 'PT' (PathTracer) needs a scene on the GPU".
SceneGpu& requireSceneGpu(const Scene* scene, const std::string& pass, const std::string& type);

// Scene-kind kernels. What a scene lacks, as defines for the kernels that trace it, so that they are built without
// the code of it: on lavapipe a kernel costs all of its code for every pixel, branches no pixel takes included
// (README, "What a kernel costs on lavapipe"). GHOST_SCENE_NO_TRIANGLES where the mesh is empty (shaders/bvh.glsl:
// no ray meets a surface), GHOST_SCENE_NO_MEDIUM_EMISSION where no volume names an emission or a temperature grid
// (shaders/volume/Volume.glsl volumeEmission: no emission lookup at any collision). Empty for no scene, and while
// specialization is off: a kernel built without them is right for every scene. A pass that traces the scene builds
// its kernels with these in compile() (the graph recompiles when the scene changes); SceneGpu::bind refuses a kernel
// built for a scene kind this one is not.
constexpr const char* kSceneNoTrianglesDefine = "GHOST_SCENE_NO_TRIANGLES";
constexpr const char* kSceneNoMediumEmissionDefine = "GHOST_SCENE_NO_MEDIUM_EMISSION";
std::vector<gpu::ShaderDefine> sceneKernelDefines(const Scene* scene);
// On by default; GHOST_FULL_KERNELS=1 in the environment turns it off for the process (every kernel built whole, to
// compare images and timings), as does this call (tests).
void setSceneKernelSpecialization(bool on);
bool sceneKernelSpecialization();

}  // namespace ghost
