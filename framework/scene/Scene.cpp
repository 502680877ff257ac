// Scene: loads the parts of a SceneDesc and keeps them current.
#include "scene/Scene.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/Error.h"
#include "core/Log.h"

namespace ghost {

namespace {

// Float resolves a position at distance D from the origin of a ray only to about D * 2^-24. A camera far outside
// the scene puts every hit point, majorant-cell crossing and shadow-ray origin that far down the ray, where that
// error grows beside the scene's own size (a camera at 1e38 rendered noise, 50x slower). Beyond kRefuseScale
// scene sizes the error is more than a tenth of the scene: refused. Beyond kWarnScale it is more than a
// thousandth of the scene: a warning. Lights and geometry count as the scene; an environment-only scene (no
// bounds) has no limit, as there only directions matter.
constexpr double kPositionEpsilon = 1.0 / 16777216.0;  // 2^-24
constexpr double kRefuseScale = 0.1 / kPositionEpsilon;  // ~1.7e6
constexpr double kWarnScale = 1e-3 / kPositionEpsilon;   // ~1.7e4

void checkCameraDistance(const SceneDesc& d, Bounds3f bounds, const std::string& context) {
    for (const LightDesc& l : d.lights)
        if (l.type == LightType::Quad) {
            bounds.expand(l.position - 0.5f * (l.u + l.v));
            bounds.expand(l.position + 0.5f * (l.u + l.v));
        } else {
            bounds.expand(l.position);
        }
    if (bounds.empty()) return;
    const double size = std::max(double(length(bounds.diagonal())), 1e-6);
    auto check = [&](float3 p, const std::string& key) {
        const float3 nearest = min(max(p, bounds.pMin), bounds.pMax);
        const double dx = double(p.x) - nearest.x, dy = double(p.y) - nearest.y, dz = double(p.z) - nearest.z;
        const double distance = std::sqrt(dx * dx + dy * dy + dz * dz);  // in double: 1e38 squared overflows float
        const double scale = distance / size;
        if (scale <= kWarnScale) return;
        char text[640];
        std::snprintf(text, sizeof text,
                      "%s: %s: [%g, %g, %g] is %.3g from the scene's bounds, %.3g times the scene's size (%.3g): "
                      "float resolves positions that far along a ray only to about %.3g",
                      context.c_str(), key.c_str(), p.x, p.y, p.z, distance, scale, size, distance * kPositionEpsilon);
        if (scale > kRefuseScale) {
            char limit[160];
            std::snprintf(limit, sizeof limit, ", more than a tenth of the scene; expected the camera within %lld "
                          "scene sizes of the scene (distance at most %.3g)", (long long)kRefuseScale, kRefuseScale * size);
            fail(std::string(text) + limit);
        }
        log::warn(text, " (", 100.0 * distance * kPositionEpsilon / size,
                  "% of the scene): hit points and volume steps lose precision; move the camera closer or narrow fovY");
    };
    check(d.camera.position, "camera.position");
    for (size_t i = 0; i < d.camera.keyframes.size(); ++i)
        check(d.camera.keyframes[i].position, "camera.keyframes[" + std::to_string(i) + "].position");
}

}  // namespace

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

    checkCameraDistance(d, scene->mBounds, context);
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
