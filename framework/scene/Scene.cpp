// Scene: loads the parts of a SceneDesc and keeps them current.
#include "scene/Scene.h"

#include <chrono>

#include "core/Error.h"
#include "core/Log.h"

namespace ghost {

std::unique_ptr<Scene> Scene::load(const std::filesystem::path& path, const SceneLoadOptions& options) {
    return create(loadSceneFile(path, options.file), options);
}

std::unique_ptr<Scene> Scene::create(SceneDesc desc, const SceneLoadOptions& options) {
    const auto t0 = std::chrono::steady_clock::now();
    auto scene = std::unique_ptr<Scene>(new Scene());
    scene->mDesc = std::move(desc);
    const SceneDesc& d = scene->mDesc;
    const std::string context = "scene '" + d.sourceFile.string() + "'";

    for (size_t i = 0; i < d.meshes.size(); ++i) {
        TriangleMesh m = loadGltf(d.meshes[i].file, d.meshes[i].transform.matrix(),
                                  context + ": meshes[" + std::to_string(i) + "]");
        scene->mMesh.append(m);
    }
    scene->mBvh = BVH::build(scene->mMesh, options.bvh);
    scene->mBounds.expand(scene->mMesh.bounds());

    for (size_t i = 0; i < d.volumes.size(); ++i) {
        const std::string where = context + ": volumes[" + std::to_string(i) + "] '" + d.volumes[i].name + "'";
        scene->mVolumes.emplace_back(d.volumes[i], options.volume, where);
        scene->mBounds.expand(scene->mVolumes.back().frame().worldBounds);
    }

    float envPower = 0.f;
    float3 envAverage;
    if (d.environment.kind == EnvironmentDesc::Kind::File) {
        scene->mEnvironment = EnvMap::fromFile(d.environment.file, d.environment.intensity, d.environment.rotateDegrees, context);
    } else if (d.environment.kind == EnvironmentDesc::Kind::Color) {
        scene->mEnvironment = EnvMap::constant(d.environment.color);
    }
    if (scene->mEnvironment) {
        // pbrt-v4's infinite-light power: pi r^2 times the luminance integrated over the sphere.
        const float r = scene->mBounds.empty() ? 1.f : 0.5f * length(scene->mBounds.diagonal());
        envPower = kPi * r * r * scene->mEnvironment->luminanceIntegral();
        envAverage = scene->mEnvironment->averageRadiance();
    }
    scene->mLights = LightList::build(d.lights, scene->mMesh, envPower, envAverage);

    scene->mCamera = Camera(d.camera, d.render.width, d.render.height);
    scene->mLoadSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    log::info(context, ": ", scene->mMesh.triangleCount(), " triangles, ", scene->mVolumes.size(), " volumes, ",
              scene->mLights.size(), " lights, loaded in ", scene->mLoadSeconds, " s");
    return scene;
}

SceneChanges Scene::update(double time, uint32_t frameIndex) {
    SceneChanges changes;
    mCamera.update(time, frameIndex);
    changes.camera = mCamera.animated() || frameIndex == 0;
    for (uint32_t i = 0; i < mVolumes.size(); ++i)
        if (mVolumes[i].update(time)) changes.volumes.push_back(i);
    return changes;
}

}  // namespace ghost
