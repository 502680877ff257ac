#include "gpu/Reflection.h"

#include <map>
#include <unordered_map>

#include "core/Error.h"

namespace ghost::gpu {

namespace {

// The subset of SPIR-V opcodes, decorations and enums that reflection reads.
enum Op : uint32_t {
    OpName = 5,
    OpMemberName = 6,
    OpExecutionMode = 16,
    OpTypeVoid = 19,
    OpTypeBool = 20,
    OpTypeInt = 21,
    OpTypeFloat = 22,
    OpTypeVector = 23,
    OpTypeMatrix = 24,
    OpTypeImage = 25,
    OpTypeSampler = 26,
    OpTypeSampledImage = 27,
    OpTypeArray = 28,
    OpTypeRuntimeArray = 29,
    OpTypeStruct = 30,
    OpTypePointer = 32,
    OpConstant = 43,
    OpVariable = 59,
    OpDecorate = 71,
    OpMemberDecorate = 72,
};
enum Decoration : uint32_t {
    DecBlock = 2,
    DecBufferBlock = 3,
    DecArrayStride = 6,
    DecMatrixStride = 7,
    DecNonWritable = 24,
    DecNonReadable = 25,
    DecBinding = 33,
    DecDescriptorSet = 34,
    DecOffset = 35,
};
enum StorageClass : uint32_t { UniformConstant = 0, Uniform = 2, PushConstant = 9, StorageBuffer = 12 };
constexpr uint32_t kExecutionModeLocalSize = 17;

struct Type {
    uint32_t op = 0;
    std::vector<uint32_t> operands;  // words after the result id
};

struct MemberDecor {
    uint32_t offset = 0, matrixStride = 0;
    bool nonWritable = false, nonReadable = false;
};

struct Module {
    std::unordered_map<uint32_t, std::string> names;
    std::unordered_map<uint32_t, std::map<uint32_t, std::string>> memberNames;
    std::unordered_map<uint32_t, Type> types;
    std::unordered_map<uint32_t, uint32_t> constants;
    std::unordered_map<uint32_t, std::map<uint32_t, uint32_t>> decorations;  // id -> decoration -> first literal
    std::unordered_map<uint32_t, std::map<uint32_t, MemberDecor>> memberDecor;
    struct Var {
        uint32_t id, pointerType, storage;
    };
    std::vector<Var> variables;
    std::array<uint32_t, 3> localSize{1, 1, 1};

    bool has(uint32_t id, uint32_t dec) const {
        auto it = decorations.find(id);
        return it != decorations.end() && it->second.count(dec);
    }
    uint32_t dec(uint32_t id, uint32_t d, uint32_t def = 0) const {
        auto it = decorations.find(id);
        if (it == decorations.end()) return def;
        auto j = it->second.find(d);
        return j == it->second.end() ? def : j->second;
    }
    const Type& type(uint32_t id) const {
        auto it = types.find(id);
        if (it == types.end()) fail("SPIR-V reflection: unknown type id ", id);
        return it->second;
    }
    std::string name(uint32_t id) const {
        auto it = names.find(id);
        return it == names.end() ? "" : it->second;
    }
};

std::string readString(const uint32_t* words, size_t count) {
    std::string s;
    for (size_t i = 0; i < count; ++i)
        for (int b = 0; b < 4; ++b) {
            char c = char((words[i] >> (8 * b)) & 0xff);
            if (c == 0) return s;
            s += c;
        }
    return s;
}

Module parse(const std::vector<uint32_t>& spirv) {
    if (spirv.size() < 5 || spirv[0] != 0x07230203) fail("SPIR-V reflection: not a SPIR-V module");
    Module m;
    for (size_t i = 5; i < spirv.size();) {
        const uint32_t wordCount = spirv[i] >> 16, op = spirv[i] & 0xffff;
        if (wordCount == 0 || i + wordCount > spirv.size()) fail("SPIR-V reflection: truncated module");
        const uint32_t* w = &spirv[i + 1];
        const size_t n = wordCount - 1;
        switch (op) {
            case OpName: m.names[w[0]] = readString(w + 1, n - 1); break;
            case OpMemberName: m.memberNames[w[0]][w[1]] = readString(w + 2, n - 2); break;
            case OpExecutionMode:
                if (w[1] == kExecutionModeLocalSize && n >= 5) m.localSize = {w[2], w[3], w[4]};
                break;
            case OpTypeVoid: case OpTypeBool: case OpTypeInt: case OpTypeFloat: case OpTypeVector:
            case OpTypeMatrix: case OpTypeImage: case OpTypeSampler: case OpTypeSampledImage: case OpTypeArray:
            case OpTypeRuntimeArray: case OpTypeStruct: case OpTypePointer:
                m.types[w[0]] = Type{op, std::vector<uint32_t>(w + 1, w + n)};
                break;
            case OpConstant:
                if (n >= 3) m.constants[w[1]] = w[2];
                break;
            case OpVariable: m.variables.push_back({w[1], w[0], w[2]}); break;
            case OpDecorate: m.decorations[w[0]][w[1]] = n > 2 ? w[2] : 1; break;
            case OpMemberDecorate: {
                auto& md = m.memberDecor[w[0]][w[1]];
                if (w[2] == DecOffset) md.offset = w[3];
                if (w[2] == DecMatrixStride) md.matrixStride = w[3];
                if (w[2] == DecNonWritable) md.nonWritable = true;
                if (w[2] == DecNonReadable) md.nonReadable = true;
                break;
            }
            default: break;
        }
        i += wordCount;
    }
    return m;
}

struct TypeDesc {
    uint32_t size = 0;
    ScalarType scalar = ScalarType::Other;
    uint32_t components = 0;
    std::string name;
};

TypeDesc describe(const Module& m, uint32_t typeId, uint32_t matrixStride = 0) {
    const Type& t = m.type(typeId);
    switch (t.op) {
        case OpTypeBool: return {4, ScalarType::Bool, 1, "bool"};
        case OpTypeInt: {
            bool isSigned = t.operands[1] != 0;
            uint32_t bytes = t.operands[0] / 8;
            return {bytes, isSigned ? ScalarType::Int : ScalarType::Uint, 1, isSigned ? "int" : "uint"};
        }
        case OpTypeFloat: return {t.operands[0] / 8, ScalarType::Float, 1, t.operands[0] == 64 ? "double" : "float"};
        case OpTypeVector: {
            TypeDesc c = describe(m, t.operands[0]);
            uint32_t count = t.operands[1];
            std::string prefix = c.scalar == ScalarType::Float ? "" : c.scalar == ScalarType::Int ? "i"
                                                                   : c.scalar == ScalarType::Uint ? "u" : "b";
            return {c.size * count, c.scalar, count, prefix + "vec" + std::to_string(count)};
        }
        case OpTypeMatrix: {
            TypeDesc col = describe(m, t.operands[0]);
            uint32_t cols = t.operands[1];
            uint32_t stride = matrixStride ? matrixStride : col.size;
            return {stride * cols, col.scalar, col.components * cols,
                    "mat" + std::to_string(cols) + (col.components == cols ? "" : "x" + std::to_string(col.components))};
        }
        case OpTypeArray: {
            TypeDesc e = describe(m, t.operands[0], matrixStride);
            auto it = m.constants.find(t.operands[1]);
            uint32_t len = it == m.constants.end() ? 1 : it->second;
            uint32_t stride = m.dec(typeId, DecArrayStride, e.size);
            return {stride * len, e.scalar, 0, e.name + "[" + std::to_string(len) + "]"};
        }
        case OpTypeRuntimeArray: return {0, ScalarType::Other, 0, describe(m, t.operands[0]).name + "[]"};
        case OpTypeStruct: {
            uint32_t size = 0;
            auto md = m.memberDecor.find(typeId);
            for (uint32_t i = 0; i < t.operands.size(); ++i) {
                const MemberDecor d = md != m.memberDecor.end() && md->second.count(i) ? md->second.at(i) : MemberDecor{};
                size = std::max(size, d.offset + describe(m, t.operands[i], d.matrixStride).size);
            }
            return {size, ScalarType::Other, 0, m.name(typeId)};
        }
        default: return {0, ScalarType::Other, 0, "?"};
    }
}

void flattenMembers(const Module& m, uint32_t structId, uint32_t baseOffset, const std::string& prefix,
                    std::vector<BlockMember>& out) {
    const Type& t = m.type(structId);
    auto names = m.memberNames.find(structId);
    auto md = m.memberDecor.find(structId);
    for (uint32_t i = 0; i < t.operands.size(); ++i) {
        const MemberDecor d = md != m.memberDecor.end() && md->second.count(i) ? md->second.at(i) : MemberDecor{};
        std::string name = names != m.memberNames.end() && names->second.count(i) ? names->second.at(i)
                                                                                   : "_m" + std::to_string(i);
        TypeDesc td = describe(m, t.operands[i], d.matrixStride);
        const std::string full = prefix.empty() ? name : prefix + "." + name;
        out.push_back({full, baseOffset + d.offset, td.size, td.scalar, td.components,
                       m.type(t.operands[i]).op == OpTypeStruct ? "struct" : td.name});
        if (m.type(t.operands[i]).op == OpTypeStruct) flattenMembers(m, t.operands[i], baseOffset + d.offset, full, out);
    }
}

Block makeBlock(const Module& m, uint32_t structId) {
    Block b;
    b.typeName = m.name(structId);
    b.size = describe(m, structId).size;
    flattenMembers(m, structId, 0, "", b.members);
    return b;
}

std::optional<Format> imageFormat(uint32_t spvFormat) {
    switch (spvFormat) {
        case 1: return Format::RGBA32Float;
        case 2: return Format::RGBA16Float;
        case 3: return Format::R32Float;
        case 4: return Format::RGBA8Unorm;
        case 6: return Format::RG32Float;
        case 9: return Format::R16Float;
        case 15: return Format::R8Unorm;
        case 30: return Format::RGBA32Uint;
        case 33: return Format::R32Uint;
        case 35: return Format::RG32Uint;
        default: return std::nullopt;
    }
}

}  // namespace

const char* bindingKindName(BindingKind k) {
    switch (k) {
        case BindingKind::StorageBuffer: return "storage buffer";
        case BindingKind::UniformBuffer: return "uniform buffer";
        case BindingKind::StorageImage: return "storage image";
        case BindingKind::SampledImage: return "sampled image";
        case BindingKind::CombinedImageSampler: return "sampler2D/3D";
        case BindingKind::Sampler: return "sampler";
    }
    return "?";
}

const BlockMember* Block::find(const std::string& name) const {
    for (const auto& mem : members)
        if (mem.name == name) return &mem;
    return nullptr;
}

const BindingInfo* ProgramReflection::find(const std::string& name) const {
    for (const auto& b : bindings)
        if (b.name == name) return &b;
    for (const auto& b : bindings)
        if (!b.typeName.empty() && b.typeName == name) return &b;
    return nullptr;
}

std::string ProgramReflection::bindingNames() const {
    std::string s;
    for (const auto& b : bindings) s += (s.empty() ? "" : ", ") + b.name;
    if (pushConstants) s += (s.empty() ? "" : ", ") + pushConstantName + " (push constants)";
    return s.empty() ? "none" : s;
}

ProgramReflection reflectSpirv(const std::vector<uint32_t>& spirv) {
    Module m = parse(spirv);
    ProgramReflection r;
    r.localSize = m.localSize;
    for (const auto& v : m.variables) {
        if (v.storage != UniformConstant && v.storage != Uniform && v.storage != StorageBuffer &&
            v.storage != PushConstant)
            continue;
        const Type& ptr = m.type(v.pointerType);
        uint32_t typeId = ptr.operands[1];
        if (v.storage == PushConstant) {
            r.pushConstants = makeBlock(m, typeId);
            r.pushConstantName = m.name(v.id).empty() ? r.pushConstants->typeName : m.name(v.id);
            continue;
        }
        BindingInfo b;
        b.set = m.dec(v.id, DecDescriptorSet);
        b.binding = m.dec(v.id, DecBinding);
        // Arrays of descriptors.
        while (m.type(typeId).op == OpTypeArray || m.type(typeId).op == OpTypeRuntimeArray) {
            const Type& arr = m.type(typeId);
            if (arr.op == OpTypeArray) {
                auto it = m.constants.find(arr.operands[1]);
                b.count *= it == m.constants.end() ? 1 : it->second;
            }
            typeId = arr.operands[0];
        }
        const Type& t = m.type(typeId);
        b.readable = !m.has(v.id, DecNonReadable);
        b.writable = !m.has(v.id, DecNonWritable);
        if (t.op == OpTypeStruct) {
            const bool isStorage = v.storage == StorageBuffer || m.has(typeId, DecBufferBlock);
            b.kind = isStorage ? BindingKind::StorageBuffer : BindingKind::UniformBuffer;
            b.typeName = m.name(typeId);
            b.block = makeBlock(m, typeId);
            if (isStorage) {
                // readonly / writeonly buffers decorate every member.
                auto md = m.memberDecor.find(typeId);
                bool allNonWritable = md != m.memberDecor.end(), allNonReadable = md != m.memberDecor.end();
                for (uint32_t i = 0; i < t.operands.size(); ++i) {
                    MemberDecor d = md != m.memberDecor.end() && md->second.count(i) ? md->second.at(i) : MemberDecor{};
                    allNonWritable &= d.nonWritable;
                    allNonReadable &= d.nonReadable;
                }
                if (allNonWritable) b.writable = false;
                if (allNonReadable) b.readable = false;
            } else {
                b.writable = false;
            }
        } else if (t.op == OpTypeImage || t.op == OpTypeSampledImage) {
            const Type& img = t.op == OpTypeImage ? t : m.type(t.operands[0]);
            const uint32_t dim = img.operands[1], sampled = img.operands[5];
            b.imageDims = dim == 2 ? 3 : 2;
            if (t.op == OpTypeSampledImage) {
                b.kind = BindingKind::CombinedImageSampler;
                b.writable = false;
            } else if (sampled == 2) {
                b.kind = BindingKind::StorageImage;
                b.imageFormat = imageFormat(img.operands[6]);
            } else {
                b.kind = BindingKind::SampledImage;
                b.writable = false;
            }
        } else if (t.op == OpTypeSampler) {
            b.kind = BindingKind::Sampler;
            b.writable = false;
        } else {
            continue;
        }
        b.name = m.name(v.id).empty() ? b.typeName : m.name(v.id);
        r.bindings.push_back(std::move(b));
    }
    return r;
}

}  // namespace ghost::gpu
