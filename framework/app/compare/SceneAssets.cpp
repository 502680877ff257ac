#include "SceneAssets.h"

#include <nlohmann/json.hpp>

#include "core/Error.h"
#include "core/File.h"
#include "core/Hash.h"

namespace ghost::compare {

namespace fs = std::filesystem;

namespace {

// The files a .gltf references by relative URI (buffers, images); a .glb carries its own.
void addGltfDependencies(const fs::path& gltf, std::vector<fs::path>& out) {
    if (gltf.extension() != ".gltf") return;
    auto doc = nlohmann::json::parse(readTextFile(gltf), nullptr, false);
    if (doc.is_discarded()) fail("glTF '", gltf.string(), "': not valid JSON");
    for (const char* key : {"buffers", "images"})
        if (doc.contains(key) && doc[key].is_array())
            for (const auto& item : doc[key])
                if (item.contains("uri") && item["uri"].is_string()) {
                    const std::string uri = item["uri"];
                    if (uri.rfind("data:", 0) != 0) out.push_back(gltf.parent_path() / uri);
                }
}

}  // namespace

std::vector<fs::path> sceneAssets(const SceneDesc& desc) {
    std::vector<fs::path> files{desc.sourceFile};
    for (const auto& v : desc.volumes)
        if (v.isSequence)
            for (int f = v.firstFrame; f <= v.lastFrame; ++f) files.push_back(v.framePath(f));
        else
            files.push_back(v.file);
    for (const auto& m : desc.meshes) {
        files.push_back(m.file);
        addGltfDependencies(m.file, files);
    }
    if (desc.environment.kind == EnvironmentDesc::Kind::File) files.push_back(desc.environment.file);
    return files;
}

std::string hashSceneContent(const SceneDesc& desc) {
    Hasher h;
    for (const auto& file : sceneAssets(desc)) {
        const auto bytes = readBinaryFile(file);  // a missing asset fails naming it
        h.add(file.string());
        h.add(uint64_t(bytes.size()));
        h.add(bytes.data(), bytes.size());
    }
    return h.hex();
}

bool sceneIsAnimated(const SceneDesc& desc) {
    if (!desc.camera.keyframes.empty()) return true;
    for (const auto& v : desc.volumes)
        if (v.isSequence && v.frameCount() > 1) return true;
    return false;
}

}  // namespace ghost::compare
