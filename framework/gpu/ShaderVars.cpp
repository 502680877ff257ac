#include "gpu/ShaderVars.h"

#include "gpu/Buffer.h"
#include "gpu/Texture.h"

namespace ghost::gpu {

namespace {

std::string memberList(const Block& block) {
    std::string s;
    for (const auto& m : block.members) s += (s.empty() ? "" : ", ") + m.name;
    return s.empty() ? "none" : s;
}

const char* scalarName(int s) {
    switch (ScalarType(s)) {
        case ScalarType::Float: return "float";
        case ScalarType::Int: return "int";
        case ScalarType::Uint: return "uint";
        case ScalarType::Bool: return "bool";
        default: return "other";
    }
}

}  // namespace

ShaderVars::ShaderVars(std::shared_ptr<ComputePipeline> pipeline) : mPipeline(std::move(pipeline)) {
    const auto& refl = mPipeline->reflection();
    mSlots.resize(refl.bindings.size());
    for (size_t i = 0; i < refl.bindings.size(); ++i) {
        const auto& b = refl.bindings[i];
        mSlots[i].buffers.resize(b.count);
        mSlots[i].textures.resize(b.count);
        mSlots[i].samplers.resize(b.count);
        if (b.kind == BindingKind::UniformBuffer) mSlots[i].uniformData.assign(b.block.size, 0);
    }
    if (refl.pushConstants) mPushData.assign(refl.pushConstants->size, 0);
}

ShaderVars::Var ShaderVars::operator[](const std::string& name) {
    const auto& refl = mPipeline->reflection();
    for (size_t i = 0; i < refl.bindings.size(); ++i)
        if (refl.bindings[i].name == name) return Var(this, int(i), false, "", 0);
    for (size_t i = 0; i < refl.bindings.size(); ++i)
        if (!refl.bindings[i].typeName.empty() && refl.bindings[i].typeName == name) return Var(this, int(i), false, "", 0);
    if (refl.pushConstants && (name == refl.pushConstantName || name == refl.pushConstants->typeName))
        return Var(this, -1, true, "", 0);
    fail("program '", mPipeline->name(), "': no variable '", name, "' (variables: ", refl.bindingNames(), ")");
}

bool ShaderVars::has(const std::string& name) const {
    const auto& refl = mPipeline->reflection();
    if (refl.find(name)) return true;
    return refl.pushConstants && (name == refl.pushConstantName || name == refl.pushConstants->typeName);
}

void ShaderVars::checkComplete() const {
    const auto& refl = mPipeline->reflection();
    for (size_t i = 0; i < refl.bindings.size(); ++i) {
        const auto& b = refl.bindings[i];
        const auto& s = mSlots[i];
        for (uint32_t e = 0; e < b.count; ++e) {
            bool bound = false;
            switch (b.kind) {
                case BindingKind::StorageBuffer: bound = s.buffers[e] != nullptr; break;
                case BindingKind::UniformBuffer: bound = true; break;  // shadow data if no buffer
                case BindingKind::StorageImage:
                case BindingKind::SampledImage: bound = s.textures[e] != nullptr; break;
                case BindingKind::CombinedImageSampler: bound = s.textures[e] && s.samplers[e]; break;
                case BindingKind::Sampler: bound = s.samplers[e] != nullptr; break;
            }
            if (!bound)
                fail("program '", mPipeline->name(), "': variable '", b.name, "'",
                     b.count > 1 ? "[" + std::to_string(e) + "]" : "", " (", bindingKindName(b.kind),
                     ") is not bound", b.kind == BindingKind::CombinedImageSampler ? " (needs a texture and a sampler)" : "");
        }
    }
}

std::string ShaderVars::Var::describe() const {
    const auto& refl = mVars->mPipeline->reflection();
    std::string base = mPush ? refl.pushConstantName : refl.bindings[size_t(mBinding)].name;
    return "program '" + mVars->mPipeline->name() + "': '" + base + (mMember.empty() ? "" : "." + mMember) + "'";
}

ShaderVars::Var ShaderVars::Var::operator[](const std::string& member) const {
    const auto& refl = mVars->mPipeline->reflection();
    const Block* block = nullptr;
    if (mPush) block = &*refl.pushConstants;
    else if (refl.bindings[size_t(mBinding)].kind == BindingKind::UniformBuffer) block = &refl.bindings[size_t(mBinding)].block;
    if (!block) fail(describe(), " is a ", bindingKindName(refl.bindings[size_t(mBinding)].kind), ", it has no members");
    std::string full = mMember.empty() ? member : mMember + "." + member;
    if (!block->find(full)) fail(describe(), " has no member '", member, "' (members: ", memberList(*block), ")");
    return Var(mVars, mBinding, mPush, full, mIndex);
}

ShaderVars::Var ShaderVars::Var::operator[](uint32_t index) const {
    if (mPush || !mMember.empty()) fail(describe(), ": indexing members is not supported; set the array with setBytes");
    const auto& b = mVars->mPipeline->reflection().bindings[size_t(mBinding)];
    if (index >= b.count) fail(describe(), ": index ", index, " is out of range (array of ", b.count, ")");
    return Var(mVars, mBinding, false, "", index);
}

const ShaderVars::Var& ShaderVars::Var::operator=(const std::shared_ptr<Buffer>& buffer) const {
    if (mPush || !mMember.empty()) fail(describe(), " is a block member, not a buffer binding");
    const auto& b = mVars->mPipeline->reflection().bindings[size_t(mBinding)];
    if (b.kind != BindingKind::StorageBuffer && b.kind != BindingKind::UniformBuffer)
        fail(describe(), " is a ", bindingKindName(b.kind), ", got a buffer");
    if (!buffer) fail(describe(), ": null buffer");
    if (buffer->size() < b.block.size)
        fail(describe(), " needs at least ", b.block.size, " bytes, buffer '", buffer->name(), "' has ", buffer->size());
    mVars->mSlots[size_t(mBinding)].buffers[mIndex] = buffer;
    return *this;
}

const ShaderVars::Var& ShaderVars::Var::operator=(const std::shared_ptr<Texture>& texture) const {
    if (mPush || !mMember.empty()) fail(describe(), " is a block member, not a texture binding");
    const auto& b = mVars->mPipeline->reflection().bindings[size_t(mBinding)];
    if (b.kind != BindingKind::StorageImage && b.kind != BindingKind::SampledImage &&
        b.kind != BindingKind::CombinedImageSampler)
        fail(describe(), " is a ", bindingKindName(b.kind), ", got a texture");
    if (!texture) fail(describe(), ": null texture");
    const uint32_t dims = texture->type() == TextureType::Texture3D ? 3 : 2;
    if (dims != b.imageDims)
        fail(describe(), " is a ", b.imageDims, "D image, texture '", texture->name(), "' is ", dims, "D");
    if (b.imageFormat && *b.imageFormat != texture->format())
        fail(describe(), " is declared ", formatName(*b.imageFormat), ", texture '", texture->name(), "' is ",
             formatName(texture->format()));
    mVars->mSlots[size_t(mBinding)].textures[mIndex] = texture;
    return *this;
}

const ShaderVars::Var& ShaderVars::Var::operator=(const std::shared_ptr<Sampler>& sampler) const {
    if (mPush || !mMember.empty()) fail(describe(), " is a block member, not a sampler binding");
    const auto& b = mVars->mPipeline->reflection().bindings[size_t(mBinding)];
    if (b.kind != BindingKind::Sampler && b.kind != BindingKind::CombinedImageSampler)
        fail(describe(), " is a ", bindingKindName(b.kind), ", got a sampler");
    if (!sampler) fail(describe(), ": null sampler");
    mVars->mSlots[size_t(mBinding)].samplers[mIndex] = sampler;
    return *this;
}

void ShaderVars::Var::setBytes(const void* data, size_t size, int scalar) const {
    const auto& refl = mVars->mPipeline->reflection();
    if (mMember.empty()) fail(describe(), ": assign a member (e.g. [\"name\"]), not the block itself");
    if (scalar == int(ScalarType::Bool)) {  // GLSL bool is 32 bits
        const uint32_t v = *static_cast<const bool*>(data) ? 1u : 0u;
        const Block& block = mPush ? *refl.pushConstants : refl.bindings[size_t(mBinding)].block;
        const BlockMember* m = block.find(mMember);
        if (m->scalar != ScalarType::Bool && m->scalar != ScalarType::Uint)
            fail(describe(), " is ", m->typeName, ", got a bool");
        return setBytes(&v, 4, int(ScalarType::Uint));
    }
    const Block& block = mPush ? *refl.pushConstants : refl.bindings[size_t(mBinding)].block;
    const BlockMember* m = block.find(mMember);
    GHOST_ASSERT(m, "member vanished");
    if (size != m->size)
        fail(describe(), " is ", m->typeName, " (", m->size, " bytes), got a value of ", size, " bytes");
    if (scalar >= 0 && m->components == 1 && ScalarType(scalar) != m->scalar &&
        !(m->scalar == ScalarType::Bool && ScalarType(scalar) == ScalarType::Uint))
        fail(describe(), " is ", m->typeName, ", got a ", scalarName(scalar));
    uint8_t* dst = mPush ? mVars->mPushData.data() : mVars->mSlots[size_t(mBinding)].uniformData.data();
    std::memcpy(dst + m->offset, data, size);
}

}  // namespace ghost::gpu
