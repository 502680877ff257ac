// ScriptScene: a scene as a Python script holds it (ghost.Scene). The file is parsed at once, so a bad file fails
// at ghost.Scene.load naming the file and the key; the scene is loaded onto a device when the first Renderer uses
// it (app::loadSceneOnDevice, as ghost-render loads it). Its camera (pose, field of view, keyframes, in the scene
// file's "camera" layout and checked by the same parser) and the time frames render at may be changed between
// renders; a changed camera is a cut for the renderers that use the scene.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/Cli.h"
#include "gpu/Gpu.h"
#include "scene/Scene.h"

namespace ghost::script {

class ScriptScene {
public:
    static std::shared_ptr<ScriptScene> load(const std::string& path);

    const std::string& path() const { return mPath; }
    const SceneDesc& desc() const { return mDesc; }
    // "scene 'path'", the prefix of messages about it.
    std::string label() const { return "scene '" + mPath + "'"; }

    nlohmann::json cameraJson() const;
    void setCameraJson(const nlohmann::json& camera);  // throws ghost::Error naming the key and what was expected
    nlohmann::json keyframesJson() const;
    void setKeyframesJson(const nlohmann::json& keyframes);
    uint64_t cameraVersion() const { return mCameraVersion; }

    // The instant every frame renders at; unset: frame f renders at f / fps (ghost-render without --time).
    const std::optional<double>& time() const { return mTime; }
    void setTime(std::optional<double> t);

    // The scene loaded on `device` (on first use, at `res`); a scene serves one device.
    Scene& onDevice(const gpu::DevicePtr& device, Resolution res);
    Resolution fileResolution() const { return {mDesc.render.width, mDesc.render.height}; }

private:
    std::string mPath;
    SceneDesc mDesc;  // camera edits land here first
    std::optional<double> mTime;
    uint64_t mCameraVersion = 0;
    gpu::DevicePtr mDevice;
    std::unique_ptr<Scene> mScene;
};

}  // namespace ghost::script
