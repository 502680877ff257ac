#include "ScriptScene.h"

#include <cmath>

#include "app/common/RenderSetup.h"
#include "core/Error.h"
#include "scene/SceneFile.h"

namespace ghost::script {

std::shared_ptr<ScriptScene> ScriptScene::load(const std::string& path) {
    auto s = std::make_shared<ScriptScene>();
    s->mPath = path;
    s->mDesc = loadSceneFile(path);
    return s;
}

nlohmann::json ScriptScene::cameraJson() const {
    return cameraToJson(mDesc.camera);
}

void ScriptScene::setCameraJson(const nlohmann::json& camera) {
    if (!camera.is_object()) fail(label(), ": camera: expected a dict in the scene file's camera layout, got ", camera.dump());
    mDesc.camera = parseCameraJson(camera, label());
    if (mScene) mScene->setCamera(mDesc.camera);
    ++mCameraVersion;
}

nlohmann::json ScriptScene::keyframesJson() const {
    const nlohmann::json c = cameraJson();
    return c.contains("keyframes") ? c["keyframes"] : nlohmann::json::array();
}

void ScriptScene::setKeyframesJson(const nlohmann::json& keyframes) {
    nlohmann::json c = cameraJson();
    c["keyframes"] = keyframes;
    setCameraJson(c);
}

void ScriptScene::setTime(std::optional<double> t) {
    if (t && !(std::isfinite(*t) && *t >= 0))
        fail(label(), ": time: expected a non-negative number of seconds (or None: frame f at f / fps), got ", *t);
    mTime = t;
}

Scene& ScriptScene::onDevice(const gpu::DevicePtr& device, Resolution res) {
    if (mScene && mDevice != device)
        fail(label(), " is loaded on device '", mDevice->info().name,
             "'; a scene serves one device: load it again for another");
    if (!mScene) {
        mScene = app::loadSceneOnDevice(device, mPath, &res);
        mScene->setCamera(mDesc.camera);
        mDevice = device;
    }
    mScene->camera().setResolution(res.width, res.height);
    return *mScene;
}

}  // namespace ghost::script
