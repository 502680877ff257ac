// ShaderVars: the values a dispatch binds, by name, checked against the program's reflection.
//
//   ShaderVars vars(pipeline);
//   vars["gOutput"] = texture;              // storage image, checked for dimension and format
//   vars["gData"] = buffer;                 // storage buffer
//   vars["gParams"]["scale"] = 2.0f;        // uniform-block member (uploaded per dispatch)
//   vars["pc"]["frame"] = 7u;               // push-constant member (block instance or type name)
//   vars["gGrids"][3] = gridBuffer;         // element of a descriptor array
//
// An unknown variable or member, a resource of the wrong kind, or a value of the wrong type or size throws
// ghost::Error naming the program, the variable and what was expected.
#pragma once

#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "gpu/ComputePipeline.h"

namespace ghost::gpu {

class Buffer;
class Texture;
class Sampler;

class ShaderVars {
public:
    explicit ShaderVars(std::shared_ptr<ComputePipeline> pipeline);

    class Var {
    public:
        Var operator[](const std::string& member) const;
        Var operator[](uint32_t arrayIndex) const;
        const Var& operator=(const std::shared_ptr<Buffer>& buffer) const;
        const Var& operator=(const std::shared_ptr<Texture>& texture) const;
        const Var& operator=(const std::shared_ptr<Sampler>& sampler) const;
        template <typename T>
        const Var& operator=(const T& value) const
            requires(std::is_trivially_copyable_v<T> && !std::is_pointer_v<T>) {
            setBytes(&value, sizeof(T), scalarOf<T>());
            return *this;
        }
        // Raw bytes into a member (arrays, structs); the size must match the member's exactly.
        void setBytes(const void* data, size_t size, int scalar = -1) const;

    private:
        friend class ShaderVars;
        template <typename T>
        static constexpr int scalarOf() {
            if constexpr (std::is_same_v<T, float>) return int(ScalarType::Float);
            else if constexpr (std::is_same_v<T, int32_t>) return int(ScalarType::Int);
            else if constexpr (std::is_same_v<T, uint32_t>) return int(ScalarType::Uint);
            else if constexpr (std::is_same_v<T, bool>) return int(ScalarType::Bool);
            else return -1;
        }
        Var(ShaderVars* vars, int binding, bool push, std::string member, uint32_t index)
            : mVars(vars), mBinding(binding), mPush(push), mMember(std::move(member)), mIndex(index) {}
        std::string describe() const;
        ShaderVars* mVars;
        int mBinding;  // index into reflection().bindings, -1 for push constants
        bool mPush;
        std::string mMember;
        uint32_t mIndex;
    };

    Var operator[](const std::string& name);
    // Whether the program declares a variable (binding or push-constant block) of that name; lets shared code
    // (e.g. the scene) bind only what a kernel uses.
    bool has(const std::string& name) const;

    const ComputePipeline& pipeline() const { return *mPipeline; }
    const std::shared_ptr<ComputePipeline>& pipelinePtr() const { return mPipeline; }
    // Throws naming the first variable that nothing was bound to.
    void checkComplete() const;

    // What a dispatch reads (framework/gpu only).
    struct Slot {
        std::vector<std::shared_ptr<Buffer>> buffers;  // per array element
        std::vector<std::shared_ptr<Texture>> textures;
        std::vector<std::shared_ptr<Sampler>> samplers;
        std::vector<uint8_t> uniformData;  // shadow of a uniform block when no buffer is bound
    };
    const std::vector<Slot>& slots() const { return mSlots; }
    const std::vector<uint8_t>& pushData() const { return mPushData; }

private:
    std::shared_ptr<ComputePipeline> mPipeline;
    std::vector<Slot> mSlots;
    std::vector<uint8_t> mPushData;
};

}  // namespace ghost::gpu
