#include "graph/RenderPassReflection.h"

#include <algorithm>
#include <cmath>

#include "core/Error.h"

namespace ghost::graph {

const char* visibilityName(Visibility v) {
    switch (v) {
        case Visibility::Input: return "input";
        case Visibility::Output: return "output";
        case Visibility::InOut: return "inout";
        case Visibility::Internal: return "internal";
    }
    return "?";
}

const char* resourceKindName(ResourceKind k) {
    switch (k) {
        case ResourceKind::Texture2D: return "texture2D";
        case ResourceKind::Texture3D: return "texture3D";
        case ResourceKind::Buffer: return "buffer";
    }
    return "?";
}

Field& Field::texture2D(float scaleX, float scaleY) {
    mKind = ResourceKind::Texture2D;
    mAbsolute = false;
    mScaleX = scaleX;
    mScaleY = scaleY;
    return *this;
}

Field& Field::texture2DAbsolute(uint32_t width, uint32_t height) {
    mKind = ResourceKind::Texture2D;
    mAbsolute = true;
    mWidth = width;
    mHeight = height;
    return *this;
}

Field& Field::texture3D(uint32_t width, uint32_t height, uint32_t depth) {
    mKind = ResourceKind::Texture3D;
    mAbsolute = true;
    mWidth = width;
    mHeight = height;
    mDepth = depth;
    return *this;
}

Field& Field::buffer(uint32_t elementSize, uint64_t elementCount) {
    GHOST_ASSERT(elementSize > 0, "field '", mName, "': buffer element size must be positive");
    mKind = ResourceKind::Buffer;
    mElementSize = elementSize;
    mElementCount = elementCount;
    return *this;
}

Field& Field::format(gpu::Format f) {
    mFormat = f;
    return *this;
}

Field& Field::flags(uint32_t f) {
    mFlags = f;
    return *this;
}

Field::Extent Field::resolve(uint32_t outputWidth, uint32_t outputHeight) const {
    Extent e;
    switch (mKind) {
        case ResourceKind::Texture2D:
            if (mAbsolute) {
                e.width = mWidth;
                e.height = mHeight;
            } else {
                e.width = std::max(1u, uint32_t(std::lround(outputWidth * mScaleX)));
                e.height = std::max(1u, uint32_t(std::lround(outputHeight * mScaleY)));
            }
            break;
        case ResourceKind::Texture3D:
            e.width = mWidth;
            e.height = mHeight;
            e.depth = mDepth;
            break;
        case ResourceKind::Buffer: {
            uint64_t count = mElementCount ? mElementCount : uint64_t(outputWidth) * outputHeight;
            e.bytes = std::max<uint64_t>(1, count) * mElementSize;
            break;
        }
    }
    return e;
}

Field& RenderPassReflection::add(const std::string& name, const std::string& description, Visibility v) {
    GHOST_ASSERT(!find(name), "field '", name, "' declared twice");
    mFields.emplace_back(name, description, v);
    return mFields.back();
}

Field& RenderPassReflection::addInput(const std::string& n, const std::string& d) { return add(n, d, Visibility::Input); }
Field& RenderPassReflection::addOutput(const std::string& n, const std::string& d) { return add(n, d, Visibility::Output); }
Field& RenderPassReflection::addInOut(const std::string& n, const std::string& d) { return add(n, d, Visibility::InOut); }
Field& RenderPassReflection::addInternal(const std::string& n, const std::string& d) {
    return add(n, d, Visibility::Internal);
}

const Field* RenderPassReflection::find(const std::string& name) const {
    for (const auto& f : mFields)
        if (f.name() == name) return &f;
    return nullptr;
}

std::string RenderPassReflection::fieldNames() const {
    std::string s;
    for (const auto& f : mFields) s += (s.empty() ? "" : ", ") + f.name() + " (" + visibilityName(f.visibility()) + ")";
    return s.empty() ? "none" : s;
}

}  // namespace ghost::graph
