// Reflection: what a compute program declares, read from its SPIR-V: descriptor bindings by name (kind, access,
// image dimension and format), uniform-block and push-constant members with offsets and sizes, and the
// workgroup size. Read from the unoptimized module, so every declared binding is there even if unused.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gpu/Formats.h"

namespace ghost::gpu {

enum class BindingKind { StorageBuffer, UniformBuffer, StorageImage, SampledImage, CombinedImageSampler, Sampler };
const char* bindingKindName(BindingKind k);

enum class ScalarType { Float, Int, Uint, Bool, Other };

struct BlockMember {
    std::string name;  // nested struct members are flattened as "outer.inner"
    uint32_t offset = 0;
    uint32_t size = 0;
    ScalarType scalar = ScalarType::Other;
    uint32_t components = 0;  // 1 scalar, 2-4 vector, 16 mat4, 0 struct or array
    std::string typeName;     // "float", "uvec2", "mat4", "float[4]", "struct"
};

struct Block {
    std::string typeName;
    uint32_t size = 0;
    std::vector<BlockMember> members;
    const BlockMember* find(const std::string& name) const;
};

struct BindingInfo {
    std::string name;      // variable name, or the block type name for an anonymous instance
    std::string typeName;  // block type name (buffers), "" for images and samplers
    uint32_t set = 0, binding = 0, count = 1;
    BindingKind kind = BindingKind::StorageBuffer;
    bool readable = true, writable = true;
    uint32_t imageDims = 0;               // 2 or 3 for images
    std::optional<Format> imageFormat;    // storage images with a declared format
    Block block;                          // uniform buffers: members; storage buffers: size of the fixed part
};

struct ProgramReflection {
    std::array<uint32_t, 3> localSize{1, 1, 1};
    std::vector<BindingInfo> bindings;
    std::optional<Block> pushConstants;
    std::string pushConstantName;  // instance name of the push-constant block

    const BindingInfo* find(const std::string& name) const;  // by variable or block type name
    std::string bindingNames() const;                        // "gOutput, gParams, ..." for error messages
};

// Throws ghost::Error on malformed SPIR-V.
ProgramReflection reflectSpirv(const std::vector<uint32_t>& spirv);

}  // namespace ghost::gpu
