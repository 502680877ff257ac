// SceneGpu: uploads a Scene into storage buffers and binds them by name (set 1, shaders/scene/SceneBindings.glsl).
#include "scene/SceneGpu.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "core/Error.h"
#include "core/Log.h"
#include "scene/Blackbody.h"

namespace ghost {

namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

std::string mib(uint64_t bytes) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.1f MiB", double(bytes) / double(1 << 20));
    return buf;
}

template <typename T>
uint64_t bytesOf(const std::vector<T>& v) {
    return uint64_t(v.size()) * sizeof(T);
}

// Planck through the CIE observer at 4096 temperatures takes ~0.1 s: once per process.
const std::vector<float4>& sharedBlackbodyTable() {
    static const std::vector<float4> table = blackbodyTable(kSceneBlackbodyMaxKelvin, kSceneBlackbodyEntries);
    return table;
}

// GLSL names of the buffer bindings (SceneBindings.glsl), in binding order after gScene.
constexpr const char* kParamsBlock = "SceneParamsBlock";
constexpr const char* kParamsMember = "gScene";
constexpr const char* kGrids = "gSceneGrids";
constexpr const char* kEnvMap = "gSceneEnvMap";

}  // namespace

SceneGpu::SceneGpu(gpu::DevicePtr device, const Scene& scene) : mDevice(std::move(device)), mScene(&scene) {
    static std::atomic<uint64_t> sNextId{1};
    mId = sNextId++;
    mUploadList = mDevice->createCommandList("scene.upload");
}

SceneGpu::~SceneGpu() {
    if (mUploadList) mUploadList->wait();
}

std::shared_ptr<SceneGpu> SceneGpu::create(gpu::DevicePtr device, const Scene& scene) {
    const auto t0 = std::chrono::steady_clock::now();
    std::shared_ptr<SceneGpu> s(new SceneGpu(std::move(device), scene));
    s->uploadStatic();
    s->uploadVolumes(true, {});
    s->update(SceneChanges{true, {}});
    log::info(s->context(), ": uploaded ", mib(s->totalBytes()), " to the GPU in ", msSince(t0), " ms");
    std::string kind;
    for (const auto& d : sceneKernelDefines(&scene)) kind += (kind.empty() ? "" : ", ") + d.name;
    if (!kind.empty())
        log::info(s->context(), ": kernels are built without what it lacks (", kind,
                  "; GHOST_FULL_KERNELS=1 builds them whole)");
    return s;
}

SceneGpu& SceneGpu::attach(gpu::DevicePtr device, Scene& scene) {
    auto gpuScene = create(std::move(device), scene);
    SceneGpu& ref = *gpuScene;
    scene.setGpu(std::move(gpuScene));
    return ref;
}

std::string SceneGpu::context() const { return "scene '" + mScene->desc().sourceFile.string() + "'"; }

uint64_t SceneGpu::totalBytes() const {
    uint64_t total = 0;
    for (const auto& u : mUploads) total += u.bytes;
    return total;
}

void SceneGpu::record(const std::string& what, uint64_t bytes, double ms) { mUploads.push_back({what, bytes, ms}); }

gpu::BufferPtr SceneGpu::makeBuffer(gpu::CommandList& cmd, const std::string& glslName, const std::string& what,
                                    const void* data, uint64_t bytes) {
    const uint64_t limit = mDevice->info().maxStorageBufferRange;
    if (bytes > limit)
        fail(context(), ": ", what, " is ", mib(bytes), " (", bytes, " bytes), more than one storage buffer can hold on '",
             mDevice->info().name, "' (maxStorageBufferRange = ", mib(limit), "); use a coarser grid or a larger device");
    const uint64_t size = std::max<uint64_t>(bytes, 16);
    auto buffer = mDevice->createBuffer({size, gpu::MemoryType::DeviceLocal, "scene." + glslName});
    if (bytes > 0) cmd.uploadBuffer(*buffer, data, bytes);
    if (bytes < size) cmd.fillBuffer(*buffer, 0, bytes, size - bytes);
    return buffer;
}

void SceneGpu::uploadStatic() {
    const Scene& s = *mScene;
    auto cmd = mDevice->createCommandList("scene.static");
    auto timed = [&](const std::string& what, auto&& body) {
        const auto t0 = std::chrono::steady_clock::now();
        uint64_t bytes = body();
        mDevice->submitAndWait(*cmd);
        cmd->reset();
        record(what, bytes, msSince(t0));
    };

    // Surfaces: BVH and mesh.
    timed("BVH (" + std::to_string(s.bvh().nodes().size()) + " nodes, " + std::to_string(s.bvh().triangles().size()) +
              " triangles)",
          [&] {
              const auto& n = s.bvh().nodes();
              const auto& t = s.bvh().triangles();
              mBvhNodes = makeBuffer(*cmd, "gSceneBvhNodes", "the BVH nodes", n.data(), bytesOf(n));
              mBvhTriangles = makeBuffer(*cmd, "gSceneBvhTriangles", "the BVH triangles", t.data(), bytesOf(t));
              return bytesOf(n) + bytesOf(t);
          });
    timed("mesh (" + std::to_string(s.mesh().vertices.size()) + " vertices, " +
              std::to_string(s.mesh().materials.size()) + " materials)",
          [&] {
              const TriangleMesh& m = s.mesh();
              mVertices = makeBuffer(*cmd, "gSceneVertices", "the mesh vertices", m.vertices.data(), bytesOf(m.vertices));
              mIndices = makeBuffer(*cmd, "gSceneIndices", "the mesh indices", m.indices.data(), bytesOf(m.indices));
              mMaterialIds = makeBuffer(*cmd, "gSceneMaterialIds", "the material ids", m.materialIds.data(),
                                        bytesOf(m.materialIds));
              mMaterials = makeBuffer(*cmd, "gSceneMaterials", "the materials", m.materials.data(), bytesOf(m.materials));
              return bytesOf(m.vertices) + bytesOf(m.indices) + bytesOf(m.materialIds) + bytesOf(m.materials);
          });

    // Lights.
    timed("lights (" + std::to_string(s.lights().size()) + ")", [&] {
        const LightList& l = s.lights();
        mLights = makeBuffer(*cmd, "gSceneLights", "the light list", l.lights().data(), bytesOf(l.lights()));
        mLightCdf = makeBuffer(*cmd, "gSceneLightCdf", "the light CDF", l.cdf().data(), bytesOf(l.cdf()));
        mTriangleLights = makeBuffer(*cmd, "gSceneTriangleLights", "the triangle light map", l.triangleLight().data(),
                                     bytesOf(l.triangleLight()));
        return bytesOf(l.lights()) + bytesOf(l.cdf()) + bytesOf(l.triangleLight());
    });

    // Environment: texture and CDFs (a 1x1 black texture for a constant colour or none).
    const EnvMap* env = s.environment();
    const bool envMap = env && !env->isConstant();
    timed(envMap ? "environment map (" + std::to_string(env->width()) + "x" + std::to_string(env->height()) + ")"
                 : "environment (constant)",
          [&] {
              gpu::TextureDesc td;
              td.width = envMap ? env->width() : 1;
              td.height = envMap ? env->height() : 1;
              td.format = gpu::Format::RGBA32Float;
              td.name = "scene.gSceneEnvMap";
              mEnvTexture = mDevice->createTexture(td);
              const float black[4] = {0, 0, 0, 1};
              const void* texels = envMap ? static_cast<const void*>(env->texels().data()) : black;
              const uint64_t texBytes = envMap ? bytesOf(env->texels()) : sizeof(black);
              cmd->uploadTexture(*mEnvTexture, texels, texBytes);
              std::vector<float> cdf;
              if (envMap) {
                  cdf = env->conditionalCdf();
                  cdf.insert(cdf.end(), env->marginalCdf().begin(), env->marginalCdf().end());
              }
              mEnvCdf = makeBuffer(*cmd, "gSceneEnvCdf", "the environment CDFs", cdf.data(), bytesOf(cdf));
              return texBytes + bytesOf(cdf);
          });
    mEnvSampler = mDevice->createSampler({gpu::Filter::Nearest, gpu::AddressMode::Repeat, gpu::AddressMode::Clamp,
                                          gpu::AddressMode::Clamp, "scene.envmap"});

    // The blackbody table, only when a volume has a temperature grid.
    bool temperature = false;
    for (const Volume& v : s.volumes()) temperature |= bool(v.frame().temperature);
    mParams.blackbodyCount = temperature ? kSceneBlackbodyEntries : 0;
    const std::vector<float4>* bb = temperature ? &sharedBlackbodyTable() : nullptr;
    timed("blackbody table", [&] {
        const uint64_t bytes = bb ? bytesOf(*bb) : 0;
        mBlackbody = makeBuffer(*cmd, "gSceneBlackbody", "the blackbody table", bb ? bb->data() : nullptr, bytes);
        return bytes;
    });

    // Constants that do not change per frame.
    mParams.lightCount = uint32_t(s.lights().size());
    mParams.quadLightCount = 0;
    for (uint32_t i = 0; i < mParams.lightCount; ++i)
        if (s.lights().lights()[i].type == uint32_t(PackedLightType::Quad)) mParams.quadLightCount = i + 1;
    mParams.triangleCount = uint32_t(s.mesh().triangleCount());
    mParams.environmentLight = s.lights().environmentIndex();
    mParams.volumeCount = uint32_t(s.volumes().size());
    mParams.boundsMin = s.bounds().pMin;
    mParams.boundsMax = s.bounds().pMax;
    if (env) {
        mParams.env = env->gpuParams();
        mParams.envAverage = env->averageRadiance();
    } else {
        mParams.env = EnvMap::constant({0, 0, 0}).gpuParams();
        mParams.env.isConstant = 1;
    }
}

void SceneGpu::uploadVolumes(bool initial, const std::vector<uint32_t>& changed) {
    ++mVolumeGeneration;
    const auto& volumes = mScene->volumes();
    if (initial) {
        // Fixed grid slots per volume.
        uint32_t next = 0;
        mSlots.assign(volumes.size(), {});
        for (size_t v = 0; v < volumes.size(); ++v) {
            const VolumeFrame& f = volumes[v].frame();
            for (auto [grid, slot] : {std::pair{&f.density, &mSlots[v].density}, std::pair{&f.emission, &mSlots[v].emission},
                                      std::pair{&f.temperature, &mSlots[v].temperature}}) {
                if (!*grid) continue;
                if (next == kSceneMaxGrids)
                    fail(context(), ": volumes[", v, "] '", volumes[v].desc().name, "': more than ", kSceneMaxGrids,
                         " grids in the scene; shaders/scene/SceneBindings.glsl has ", kSceneMaxGrids,
                         " grid slots (SCENE_MAX_GRIDS, kSceneMaxGrids)");
                *slot = next++;
            }
        }
    }

    gpu::CommandList* cmd = mUploadList.get();
    std::unique_ptr<gpu::CommandList> initialList;
    if (initial) {
        initialList = mDevice->createCommandList("scene.volumes");
        cmd = initialList.get();
    } else {
        cmd->reset();  // waits for the previous frame's upload (normally long done)
    }

    const auto t0 = std::chrono::steady_clock::now();
    uint64_t bytes = 0;
    std::vector<SceneVolumeGpu> records(volumes.size());
    std::vector<uint32_t> majorantWords;
    for (uint32_t v = 0; v < volumes.size(); ++v) {
        const Volume& vol = volumes[v];
        const VolumeFrame& f = vol.frame();
        const std::string where = "volumes[" + std::to_string(v) + "] '" + vol.desc().name + "'";
        SceneVolumeGpu& r = records[v];
        r.params = vol.gpuParams();
        r.densityGrid = mSlots[v].density, r.emissionGrid = mSlots[v].emission, r.temperatureGrid = mSlots[v].temperature;

        // Emission and temperature share one transform on the GPU.
        const NanoGrid* e = f.emission ? &*f.emission : (f.temperature ? &*f.temperature : nullptr);
        r.emissionWorldToIndex = e ? e->worldToIndex().transposed() : r.params.worldToIndex;
        if (f.emission && f.temperature && !(f.emission->worldToIndex() == f.temperature->worldToIndex()))
            fail(context(), ": ", where, ": the emission grid '", f.emission->name(), "' and the temperature grid '",
                 f.temperature->name(), "' have different transforms; the GPU expects one (resample one of them)");

        // Grids (only those of changed volumes after the first upload).
        const bool upload = initial || std::find(changed.begin(), changed.end(), v) != changed.end();
        for (auto [grid, slot] : {std::pair{&f.density, mSlots[v].density}, std::pair{&f.emission, mSlots[v].emission},
                                  std::pair{&f.temperature, mSlots[v].temperature}}) {
            if (!*grid || !upload) continue;
            const NanoGrid& g = **grid;
            const std::string what = where + ": grid '" + g.name() + "' (frame " + std::to_string(f.frame) + ")";
            mGrids[slot] = makeBuffer(*cmd, kGrids, what, g.data(), g.sizeBytes());
            bytes += g.sizeBytes();
            if (initial) record("grid '" + g.name() + "' of " + where, g.sizeBytes(), 0);
        }

        // Majorant grids, packed: header then cells, per volume.
        r.majorantOffset = uint32_t(majorantWords.size());
        MajorantGrid empty({0, 0, 0}, {0, 0, 0}, 8, 0.f);
        const MajorantGrid& m = f.majorant ? *f.majorant : empty;
        if (m.header().outside > 0.f)
            log::warn(context(), ": ", where, ": density background ", m.header().outside,
                      " is not 0; the GPU majorant walk treats space outside the grid as empty");
        const auto* h = reinterpret_cast<const uint32_t*>(&m.header());
        majorantWords.insert(majorantWords.end(), h, h + sizeof(MajorantGridHeader) / 4);
        const auto* c = reinterpret_cast<const uint32_t*>(m.cells().data());
        majorantWords.insert(majorantWords.end(), c, c + m.cells().size());
        r.params.occupancyOffset = kVolumeNoOccupancy;
        if (m.hasOccupancy()) {
            r.params.occupancyOffset = uint32_t(majorantWords.size());
            majorantWords.insert(majorantWords.end(), m.occupancy().begin(), m.occupancy().end());
        }
    }
    mVolumes = makeBuffer(*cmd, "gSceneVolumes", "the volume records", records.data(), bytesOf(records));
    mMajorants = makeBuffer(*cmd, "gSceneMajorants", "the majorant grids", majorantWords.data(), bytesOf(majorantWords));
    bytes += bytesOf(records) + bytesOf(majorantWords);
    // Unused grid slots still need a buffer bound.
    for (auto& g : mGrids)
        if (!g) g = makeBuffer(*cmd, kGrids, "an empty grid slot", nullptr, 0);

    if (initial) {
        mDevice->submitAndWait(*cmd);
        double ms = msSince(t0);
        // Spread the measured time over the grid records by size (they went in one submission).
        uint64_t gridBytes = 0;
        for (auto& u : mUploads)
            if (u.what.rfind("grid ", 0) == 0) gridBytes += u.bytes;
        for (auto& u : mUploads)
            if (u.what.rfind("grid ", 0) == 0 && gridBytes) u.ms = ms * double(u.bytes) / double(gridBytes);
        record("volumes and majorant grids", bytesOf(records) + bytesOf(majorantWords), 0);
    } else {
        mDevice->submit(*cmd);
        log::debug(context(), ": re-uploaded ", changed.size(), " volume(s), ", mib(bytes));
    }
}

void SceneGpu::update(const SceneChanges& changes) {
    mParams.camera = mScene->camera().gpuData();  // cheap; set even when only the frame index moved
    mParams.frame = mParams.camera.frameIndex;
    // What the frame before this one rendered with, for bindPrevious (released one update later).
    mPrevVolumes = mVolumes, mPrevMajorants = mMajorants;
    std::copy(std::begin(mGrids), std::end(mGrids), std::begin(mPrevGrids));
    mVolumesChanged = !changes.volumes.empty() || changes.volumeParams;
    if (mVolumesChanged) uploadVolumes(false, changes.volumes);
}

bool SceneGpu::cameraMoved() const {
    return std::memcmp(&mParams.camera.viewProj, &mParams.camera.prevViewProj, sizeof(mParams.camera.viewProj)) != 0;
}

uint64_t SceneGpu::previousVolumeBytes() const {
    if (!mVolumesChanged) return 0;
    uint64_t bytes = 0;
    auto add = [&](const gpu::BufferPtr& prev, const gpu::BufferPtr& now) {
        if (prev && prev != now) bytes += prev->size();
    };
    add(mPrevVolumes, mVolumes);
    add(mPrevMajorants, mMajorants);
    for (uint32_t i = 0; i < kSceneMaxGrids; ++i) add(mPrevGrids[i], mGrids[i]);
    return bytes;
}

void SceneGpu::bindPrevious(gpu::ShaderVars& vars) const {
    bind(vars);
    if (!mVolumesChanged) return;
    if (vars.has("gSceneVolumes")) vars["gSceneVolumes"] = mPrevVolumes;
    if (vars.has("gSceneMajorants")) vars["gSceneMajorants"] = mPrevMajorants;
    if (vars.has(kGrids))
        for (uint32_t i = 0; i < kSceneMaxGrids; ++i) vars[kGrids][i] = mPrevGrids[i];
}

gpu::BufferPtr SceneGpu::buffer(const std::string& n) const {
    const std::pair<const char*, const gpu::BufferPtr*> table[] = {
        {"gSceneVolumes", &mVolumes},           {"gSceneMajorants", &mMajorants},
        {"gSceneBvhNodes", &mBvhNodes},         {"gSceneBvhTriangles", &mBvhTriangles},
        {"gSceneVertices", &mVertices},         {"gSceneIndices", &mIndices},
        {"gSceneMaterialIds", &mMaterialIds},   {"gSceneMaterials", &mMaterials},
        {"gSceneLights", &mLights},             {"gSceneLightCdf", &mLightCdf},
        {"gSceneTriangleLights", &mTriangleLights}, {"gSceneEnvCdf", &mEnvCdf},
        {"gSceneBlackbody", &mBlackbody},
    };
    for (const auto& [name, buf] : table)
        if (n == name) return *buf;
    return nullptr;
}

namespace {
std::atomic<int> gSpecialize{-1};  // -1: not yet read from the environment

// Some volume names an emission or a temperature grid (every frame of a sequence has the grids its volume names).
bool mediumEmits(const Scene& scene) {
    for (const Volume& v : scene.volumes())
        if (!v.desc().emissionGrid.empty() || !v.desc().temperatureGrid.empty()) return true;
    return false;
}
}  // namespace

void setSceneKernelSpecialization(bool on) { gSpecialize = on ? 1 : 0; }

bool sceneKernelSpecialization() {
    int v = gSpecialize.load();
    if (v < 0) {
        const char* env = std::getenv("GHOST_FULL_KERNELS");
        v = (env && *env && std::string(env) != "0") ? 0 : 1;
        int expected = -1;
        gSpecialize.compare_exchange_strong(expected, v);
        v = gSpecialize.load();
    }
    return v == 1;
}

std::vector<gpu::ShaderDefine> sceneKernelDefines(const Scene* scene) {
    std::vector<gpu::ShaderDefine> defines;
    if (!scene || !sceneKernelSpecialization()) return defines;
    if (scene->mesh().triangleCount() == 0) defines.push_back({kSceneNoTrianglesDefine, ""});
    if (!mediumEmits(*scene)) defines.push_back({kSceneNoMediumEmissionDefine, ""});
    return defines;
}

void SceneGpu::bind(gpu::ShaderVars& vars) const {
    // A kernel built for a scene without triangles traces no surface, one built for a medium that does not emit sees
    // no emission: bound to a scene that has them it would render them invisible, so refuse (the pass should have
    // rebuilt its kernels when the graph compiled for this scene).
    bool kind = false;
    for (const auto& d : vars.pipeline().source().defines) {
        const bool triangles = d.name == kSceneNoTrianglesDefine, emission = d.name == kSceneNoMediumEmissionDefine;
        if (!triangles && !emission) continue;
        kind = true;
        if ((triangles && mParams.triangleCount > 0) || (emission && mediumEmits(*mScene)))
            fail("kernel '", vars.pipeline().name(), "' was built for a scene ",
                 triangles ? "without triangles" : "whose volumes do not emit", " (", d.name, ") and is bound to scene '",
                 mScene->desc().sourceFile.string(), "', which ",
                 triangles ? "has " + std::to_string(mParams.triangleCount) + " triangles" : std::string("has an emitting volume"),
                 ": the pass must build its kernels with sceneKernelDefines() when the plan compiles");
    }
    if (kind) {
        std::lock_guard lock(mKindMutex);
        mKindKernels.insert(vars.pipeline().name());
    }
    if (vars.has(kParamsBlock)) vars[kParamsBlock][kParamsMember].setBytes(&mParams, sizeof(mParams));
    for (const char* name : {"gSceneVolumes", "gSceneMajorants", "gSceneBvhNodes", "gSceneBvhTriangles", "gSceneVertices",
                             "gSceneIndices", "gSceneMaterialIds", "gSceneMaterials", "gSceneLights", "gSceneLightCdf",
                             "gSceneTriangleLights", "gSceneEnvCdf", "gSceneBlackbody"})
        if (vars.has(name)) vars[name] = buffer(name);
    if (vars.has(kGrids))
        for (uint32_t i = 0; i < kSceneMaxGrids; ++i) vars[kGrids][i] = mGrids[i];
    if (vars.has(kEnvMap)) {
        vars[kEnvMap] = mEnvTexture;
        vars[kEnvMap] = mEnvSampler;
    }
}

std::vector<std::string> SceneGpu::kindKernelsBound() const {
    std::lock_guard lock(mKindMutex);
    return {mKindKernels.begin(), mKindKernels.end()};
}

SceneGpu& requireSceneGpu(const Scene* scene, const std::string& pass, const std::string& type) {
    if (!scene || !scene->gpu())
        fail("pass '", pass, "' (", type, ") needs a scene on the GPU: run ghost-render with --scene FILE");
    return *scene->gpu();
}

}  // namespace ghost
