// TestUtil: shared helpers of the scene tests: asset paths, temporary folders, error capture.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "ErrorOf.h"
#include "core/Error.h"
#include "scene/SceneFile.h"

namespace ghost::test {

inline std::filesystem::path sharedAsset(const std::string& relative) {
    std::filesystem::path p = std::filesystem::path(GHOST_SHARED_DIR) / "assets" / relative;
    if (!std::filesystem::exists(p)) ADD_FAILURE() << "shared asset missing: " << p << " (is GHOST_SHARED_DIR right?)";
    return p;
}

inline std::filesystem::path generatedAsset(const std::string& name) {
    std::filesystem::path p = defaultGeneratedDir() / name;
    if (!std::filesystem::exists(p)) ADD_FAILURE() << "generated asset missing: " << p << " (build ghost-scene-assets)";
    return p;
}

inline std::filesystem::path sceneFile(const std::string& name) {
    return std::filesystem::path(GHOST_SOURCE_DIR) / "scenes" / name;
}

inline std::filesystem::path tempDir(const std::string& name) {
    auto d = std::filesystem::temp_directory_path() / ("ghost_scene_test_" + std::to_string(::getpid())) / name;
    std::filesystem::create_directories(d);
    return d;
}

}  // namespace ghost::test

#define EXPECT_CONTAINS(haystack, needle) EXPECT_NE(std::string(haystack).find(needle), std::string::npos) \
    << "'" << (haystack) << "' does not contain '" << (needle) << "'"
