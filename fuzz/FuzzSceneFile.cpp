// Scene files: parseSceneJson on the input text (what loadSceneFile does after reading the file), then the
// derived values a scene consumer asks for first (the frame count and first frame's file of each volume).
#include "FuzzCommon.h"
#include "scene/SceneFile.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    ghost::fuzz::quietLogs();
    const std::string text(reinterpret_cast<const char*>(data), size);
    ghost::SceneFileOptions options;
    options.generatedDir = "/nonexistent/generated";
    options.sharedDir = "/nonexistent/shared";
    ghost::fuzz::expectErrorOrSuccess([&] {
        ghost::SceneDesc scene = ghost::parseSceneJson(text, "fuzz/scene.json", options);
        for (const auto& v : scene.volumes) {
            volatile int frames = v.frameCount();
            (void)frames;
            (void)v.framePath(v.firstFrame);
        }
        for (const auto& m : scene.meshes) (void)m.transform.matrix();
    });
    return 0;
}
