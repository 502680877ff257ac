// Scene: everything a scene file describes, loaded on the CPU and ready to upload: volumes (NanoVDB grids and
// majorant grids per frame), one world-space triangle mesh of all glTF files with its BVH, the light list
// (scene lights, emissive triangles, environment), the environment map and the camera. update(time) advances
// animated volumes and the camera. Errors name the scene file and the entry (e.g. "volumes[0] 'cloud'").
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "scene/BVH.h"
#include "scene/Camera.h"
#include "scene/EnvMap.h"
#include "scene/Lights.h"
#include "scene/Mesh.h"
#include "scene/SceneFile.h"
#include "scene/Volume.h"

namespace ghost {

class SceneGpu;

struct SceneLoadOptions {
    SceneFileOptions file;
    VolumeLoadOptions volume;
    BVHBuildOptions bvh;
};

struct SceneChanges {
    bool camera = false;
    bool volumeParams = false;  // a volume's material was edited (re-upload the volume records, not the grids)
    std::vector<uint32_t> volumes;  // indices of volumes whose frame changed (re-upload grids and majorant)
};

class Scene {
public:
    static std::unique_ptr<Scene> load(const std::filesystem::path& path, const SceneLoadOptions& options = {});
    static std::unique_ptr<Scene> create(SceneDesc desc, const SceneLoadOptions& options = {});

    const SceneDesc& desc() const { return mDesc; }
    Camera& camera() { return mCamera; }
    // Replaces the camera's pose, field of view and keyframes (desc().camera follows); the next update() uses them.
    void setCamera(const CameraDesc& camera) {
        mDesc.camera = camera;
        mCamera.setDesc(camera);
    }
    const Camera& camera() const { return mCamera; }
    std::vector<Volume>& volumes() { return mVolumes; }
    const std::vector<Volume>& volumes() const { return mVolumes; }
    const TriangleMesh& mesh() const { return mMesh; }
    const BVH& bvh() const { return mBvh; }
    const LightList& lights() const { return mLights; }
    const EnvMap* environment() const { return mEnvironment ? &*mEnvironment : nullptr; }
    // World bounds of the meshes and volumes (the first frame of sequences).
    Bounds3f bounds() const { return mBounds; }

    SceneChanges update(double time, uint32_t frameIndex);
    double loadSeconds() const { return mLoadSeconds; }

    // The scene's GPU side (scene/SceneGpu.h) once SceneGpu::attach has uploaded it; passes reach it through
    // the Scene* the render graph gives them. Null for a CPU-only scene.
    SceneGpu* gpu() const { return mGpu.get(); }
    void setGpu(std::shared_ptr<SceneGpu> gpu) { mGpu = std::move(gpu); }

private:
    SceneDesc mDesc;
    Camera mCamera;
    std::vector<Volume> mVolumes;
    TriangleMesh mMesh;
    BVH mBvh;
    LightList mLights;
    std::optional<EnvMap> mEnvironment;
    Bounds3f mBounds;
    double mLoadSeconds = 0;
    std::shared_ptr<SceneGpu> mGpu;
};

}  // namespace ghost
