// RenderPassReflection: what a pass declares it reads and writes. Each field has a visibility (input, output,
// inout, internal), a kind (2D or 3D texture, buffer), a format, a size (relative to the graph's output
// resolution, or absolute) and flags:
//   optional   - an input that may stay unconnected (the pass checks RenderData::has)
//   history    - the resource is double-buffered by the graph and swapped every frame; the pass reads last
//                frame's copy with RenderData::history(field)
//   persistent - the contents survive from frame to frame (never cleared or aliased)
//
//   RenderPassReflection r;
//   r.addInput("color", "radiance to blur").texture2D();
//   r.addOutput("output", "blurred radiance").format(gpu::Format::RGBA32Float);
//   r.addInternal("reservoirs", "per-pixel reservoirs").buffer(32, 0).flags(Field::History);
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gpu/Formats.h"

namespace ghost::graph {

enum class Visibility { Input, Output, InOut, Internal };
enum class ResourceKind { Texture2D, Texture3D, Buffer };
const char* visibilityName(Visibility v);
const char* resourceKindName(ResourceKind k);

class Field {
public:
    enum Flags : uint32_t { None = 0, Optional = 1, History = 2, Persistent = 4 };

    Field(std::string name, std::string description, Visibility visibility)
        : mName(std::move(name)), mDescription(std::move(description)), mVisibility(visibility) {}

    // A 2D texture, by default the size of the graph's output times (scaleX, scaleY).
    Field& texture2D(float scaleX = 1.f, float scaleY = 1.f);
    Field& texture2DAbsolute(uint32_t width, uint32_t height);
    Field& texture3D(uint32_t width, uint32_t height, uint32_t depth);
    // A buffer of elementCount elements; elementCount 0 means one element per output pixel.
    Field& buffer(uint32_t elementSize, uint64_t elementCount = 0);
    Field& format(gpu::Format f);
    Field& flags(uint32_t f);

    const std::string& name() const { return mName; }
    const std::string& description() const { return mDescription; }
    Visibility visibility() const { return mVisibility; }
    ResourceKind kind() const { return mKind; }
    // Inputs without a declared format accept any format.
    std::optional<gpu::Format> declaredFormat() const { return mFormat; }
    gpu::Format formatOrDefault() const { return mFormat.value_or(gpu::Format::RGBA32Float); }
    bool isOptional() const { return mFlags & Optional; }
    bool isHistory() const { return mFlags & History; }
    bool isPersistent() const { return mFlags & Persistent; }
    bool isInput() const { return mVisibility == Visibility::Input || mVisibility == Visibility::InOut; }
    bool isOutput() const { return mVisibility == Visibility::Output || mVisibility == Visibility::InOut; }
    uint32_t elementSize() const { return mElementSize; }

    // The size this field's resource gets for a given output resolution.
    struct Extent {
        uint32_t width = 1, height = 1, depth = 1;
        uint64_t bytes = 0;  // buffers
    };
    Extent resolve(uint32_t outputWidth, uint32_t outputHeight) const;

private:
    std::string mName, mDescription;
    Visibility mVisibility;
    ResourceKind mKind = ResourceKind::Texture2D;
    std::optional<gpu::Format> mFormat;
    bool mAbsolute = false;
    float mScaleX = 1.f, mScaleY = 1.f;
    uint32_t mWidth = 0, mHeight = 0, mDepth = 1;
    uint32_t mElementSize = 0;
    uint64_t mElementCount = 0;
    uint32_t mFlags = None;
};

class RenderPassReflection {
public:
    Field& addInput(const std::string& name, const std::string& description);
    Field& addOutput(const std::string& name, const std::string& description);
    Field& addInOut(const std::string& name, const std::string& description);
    Field& addInternal(const std::string& name, const std::string& description);

    const std::vector<Field>& fields() const { return mFields; }
    const Field* find(const std::string& name) const;
    std::string fieldNames() const;  // "color (input), output (output)" for error messages

private:
    Field& add(const std::string& name, const std::string& description, Visibility v);
    std::vector<Field> mFields;
};

}  // namespace ghost::graph
