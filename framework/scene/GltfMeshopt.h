// GltfMeshopt: glTF files compressed with EXT_meshopt_compression (gltfpack, many web exports), decoded with
// meshoptimizer before tinygltf sees them. tinygltf knows nothing of the extension: it reads the uncompressed
// "fallback" buffer, which such files leave empty, and fails with "Invalid byteLength". Here every buffer view is
// copied, decoded where compressed (ATTRIBUTES, TRIANGLES, INDICES; filters OCTAHEDRAL, QUATERNION, EXPONENTIAL),
// into one binary buffer of a new in-memory GLB that tinygltf then reads like any other file.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace ghost {

// A glTF file as read from disk (once: tinygltf is handed `bytes`): its JSON and, for a .glb, the binary chunk.
struct GltfSource {
    std::string bytes;  // the whole file
    nlohmann::json json;
    std::vector<uint8_t> bin;  // .glb only: the BIN chunk (empty when the file has none)
    bool glb = false;
};

// Reads a .gltf (JSON text) or .glb (container: header, JSON chunk, optional BIN chunk), checking the container
// and the JSON (numbers beyond a double's range are named by key path). `where` prefixes messages.
GltfSource readGltfSource(const std::filesystem::path& path, bool glb, const std::string& where);

// Whether the file lists EXT_meshopt_compression in extensionsUsed or extensionsRequired.
bool usesMeshoptCompression(const nlohmann::json& json);

// The file as an uncompressed GLB: every buffer view decoded or copied into one binary chunk, the extension
// removed from the views and the extension lists. External buffers are read relative to `baseDir`.
std::vector<uint8_t> decodeMeshoptToGlb(const GltfSource& source, const std::filesystem::path& baseDir,
                                        const std::string& where);

// Writes a GLB container around a JSON document and a binary chunk (tests write compressed files with it).
std::vector<uint8_t> writeGlb(const nlohmann::json& json, const std::vector<uint8_t>& bin);
std::vector<uint8_t> writeGlb(std::string jsonText, const std::vector<uint8_t>& bin);

}  // namespace ghost
