// Formats: the texel formats the framework uses, with their sizes and GLSL image-format names.
#pragma once

#include <cstdint>
#include <string>

namespace ghost::gpu {

enum class Format : uint32_t {
    R32Float,
    RG32Float,
    RGBA32Float,
    R16Float,
    RGBA16Float,
    R8Unorm,
    RGBA8Unorm,
    R32Uint,
    RG32Uint,
    RGBA32Uint,
};

uint32_t formatBytes(Format f);
uint32_t formatChannels(Format f);
bool formatIsFloat(Format f);  // float or normalized (read as float in shaders)
// "rgba32f", "r32ui", ... as written in a GLSL layout qualifier; also what graph files use.
const char* formatName(Format f);
// Parses a formatName(); returns false for an unknown name.
bool parseFormat(const std::string& name, Format& out);

}  // namespace ghost::gpu
