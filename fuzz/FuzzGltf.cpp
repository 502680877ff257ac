// glTF: loadGltf on the input, written as a .glb when it starts with the binary container's magic "glTF" and as a
// .gltf otherwise, so one corpus exercises both the JSON and the binary paths.
#include <cstring>

#include "FuzzCommon.h"
#include "scene/Mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    ghost::fuzz::quietLogs();
    const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
    const auto path = ghost::fuzz::writeInput(data, size, binary ? "input.glb" : "input.gltf");
    ghost::fuzz::expectErrorOrSuccess([&] {
        ghost::TriangleMesh mesh = ghost::loadGltf(path, ghost::float4x4::identity(), "fuzz");
        (void)mesh.bounds();
    });
    return 0;
}
