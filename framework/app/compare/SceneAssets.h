// SceneAssets: every file a scene reads (the scene file, volume files and each frame of a sequence, glTF files
// with the buffers and images they reference, the environment EXR), and a content hash over all of them, so a
// cached render keyed by it is invalidated when any of them changes.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "scene/SceneFile.h"

namespace ghost::compare {

std::vector<std::filesystem::path> sceneAssets(const SceneDesc& desc);
// FNV-1a over the path names (relative to nothing: as resolved) and the bytes of every file.
std::string hashSceneContent(const SceneDesc& desc);
// Whether anything in the scene moves with time: a keyframed camera or a volume sequence.
bool sceneIsAnimated(const SceneDesc& desc);

}  // namespace ghost::compare
