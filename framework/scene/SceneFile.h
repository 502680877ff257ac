// SceneFile: parses a scene JSON file (format in scenes/README.md) into a plain SceneDesc. Paths are resolved
// relative to the scene file; a path starting with `${GENERATED}/` is resolved in the generated-assets folder
// (ghost-scene-gen's output), one starting with `${SHARED}/` in the shared folder (../shared: real assets). Unknown keys and bad values fail with the file, the key path and what was expected.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "scene/Math.h"

namespace ghost {

// Scale, then rotate about X, Y, Z (degrees, in that order), then translate.
struct TransformDesc {
    float3 translate{0, 0, 0};
    float3 rotateDegrees{0, 0, 0};
    float3 scale{1, 1, 1};
    float4x4 matrix() const;
};

struct CameraKeyframe {
    float time = 0;  // seconds
    float3 position;
    float3 target;
};

struct CameraDesc {
    float3 position{0, 0, 5};
    float3 target{0, 0, 0};
    float3 up{0, 1, 0};
    float fovY = 45.f;  // vertical field of view, degrees
    std::vector<CameraKeyframe> keyframes;  // sorted by time; empty = static camera
};

struct VolumeDesc {
    std::string name;
    // A single file, or a frame pattern when `isSequence`: a run of '#' is the zero-padded frame number.
    std::filesystem::path file;
    bool isSequence = false;
    int firstFrame = 0, lastFrame = 0;
    float fps = 24.f;
    bool loop = true;
    // Grid names; "" means none. With no density grid the medium has sigma_t = 0 (emission only).
    std::string densityGrid = "density";
    std::string emissionGrid;
    std::string temperatureGrid;
    float densityScale = 1.f;        // grid value -> extinction per world unit
    float3 albedo{0.8f, 0.8f, 0.8f};
    float anisotropy = 0.f;          // Henyey-Greenstein g
    float emissionScale = 1.f;
    float3 emissionColor{1, 1, 1};   // used by an emission grid when there is no temperature grid
    float temperatureScale = 1000.f; // kelvin = temperatureOffset + temperatureScale * grid value
    float temperatureOffset = 0.f;
    TransformDesc transform;

    int frameCount() const { return isSequence ? lastFrame - firstFrame + 1 : 1; }
    // The file of one frame (the frame number is ignored for a single file).
    std::filesystem::path framePath(int frame) const;
};

struct MeshDesc {
    std::filesystem::path file;  // .gltf or .glb
    TransformDesc transform;
};

enum class LightType { Quad, Point, Spot };

struct LightDesc {
    LightType type = LightType::Point;
    float3 position;             // quad: its center
    float3 u, v;                 // quad: full edge vectors; emits toward normalize(cross(u, v))
    bool twoSided = false;       // quad
    float3 direction{0, -1, 0};  // spot
    float coneAngle = 30.f;      // spot: half-angle where the intensity reaches zero, degrees
    float falloffAngle = 25.f;   // spot: half-angle where the falloff starts, degrees
    float3 emission;             // quad: radiance; point/spot: intensity (W/sr)
};

struct EnvironmentDesc {
    enum class Kind { None, File, Color } kind = Kind::None;
    std::filesystem::path file;  // lat-long EXR
    float intensity = 1.f;
    float rotateDegrees = 0.f;   // about +Y
    float3 color{0, 0, 0};       // constant radiance
};

struct RenderDesc {
    uint32_t width = 1280, height = 720;
    uint32_t maxBounces = 8;
};

struct SceneDesc {
    std::filesystem::path sourceFile;
    std::string description;
    CameraDesc camera;
    std::vector<VolumeDesc> volumes;
    std::vector<MeshDesc> meshes;
    std::vector<LightDesc> lights;
    EnvironmentDesc environment;
    RenderDesc render;
};

struct SceneFileOptions {
    // Replaces `${GENERATED}`; empty = the environment variable GHOST_GENERATED_DIR, else this build's folder.
    std::filesystem::path generatedDir;
    // Replaces `${SHARED}`; empty = the environment variable GHOST_SHARED_DIR, else the configured shared folder.
    std::filesystem::path sharedDir;
};

// The folders `${GENERATED}` and `${SHARED}` resolve to with default options.
std::filesystem::path defaultGeneratedDir();
std::filesystem::path defaultSharedDir();

SceneDesc loadSceneFile(const std::filesystem::path& path, const SceneFileOptions& options = {});
// A scene file's "camera" object, read with the checks and messages of parseSceneJson; `context` names where it came
// from ("scene 'scenes/x.json'"), and messages give its key path from "camera".
CameraDesc parseCameraJson(const nlohmann::json& camera, const std::string& context);
// The camera as a scene file's "camera" object (keyframes only when it has any).
nlohmann::json cameraToJson(const CameraDesc& camera);
// Parses scene JSON text; `path` names the file in messages and anchors relative paths.
SceneDesc parseSceneJson(const std::string& text, const std::filesystem::path& path,
                         const SceneFileOptions& options = {});

}  // namespace ghost
