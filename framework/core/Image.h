// Image I/O: float RGBA images in memory, OpenEXR read/write (float or half, named layers), PNG previews.
// Pixel (0,0) is the top-left in memory and in every file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace ghost {

struct Image {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<float> rgba;  // width * height * 4, row-major, row 0 at the top

    Image() = default;
    Image(uint32_t w, uint32_t h, float fill = 0.f) : width(w), height(h), rgba(size_t(w) * h * 4, fill) {}
    float* pixel(uint32_t x, uint32_t y) { return &rgba[(size_t(y) * width + x) * 4]; }
    const float* pixel(uint32_t x, uint32_t y) const { return &rgba[(size_t(y) * width + x) * 4]; }
    bool empty() const { return width == 0 || height == 0; }
};

enum class ExrPixelType { Float, Half };

struct ExrLayer {
    std::string name;  // "" is the default layer (channels R, G, B, A); otherwise channels name.R, name.G, ...
    const Image* image = nullptr;
};

// String attributes of an EXR header (ours are named "ghost.*"; e.g. a partial render's sample range).
using ExrAttributes = std::map<std::string, std::string>;

// Writes one image as the default layer. Every write is published whole (writeFileAtomic, core/File.h).
void writeExr(const std::filesystem::path& path, const Image& image, ExrPixelType type = ExrPixelType::Float,
              const ExrAttributes& attributes = {});
// Writes several images of the same size as named layers of one file.
void writeExr(const std::filesystem::path& path, const std::vector<ExrLayer>& layers,
              ExrPixelType type = ExrPixelType::Float, const ExrAttributes& attributes = {});
// The bytes writeExr writes (`path` only names the file in errors).
std::vector<uint8_t> encodeExr(const std::filesystem::path& path, const std::vector<ExrLayer>& layers,
                               ExrPixelType type = ExrPixelType::Float, const ExrAttributes& attributes = {});
// The string attributes of a file's header (other attribute types are left out).
ExrAttributes readExrAttributes(const std::filesystem::path& path);
// Reads a layer's R, G, B (and A, 1 when absent) as float. A single-channel layer (Y or a lone channel) is
// replicated to RGB. Errors name the file and, for a missing layer, list the layers the file has.
Image readExr(const std::filesystem::path& path, const std::string& layer = "");
// Layer names present in a file ("" for the default layer).
std::vector<std::string> listExrLayers(const std::filesystem::path& path);

// Writes 8-bit RGBA. Values are taken as display-referred in [0,1] (already tone-mapped and encoded): clamped
// and rounded, no transfer function applied.
void writePng(const std::filesystem::path& path, const Image& image);
void writePngRgba8(const std::filesystem::path& path, uint32_t width, uint32_t height, const uint8_t* rgba);

// sRGB transfer function (linear -> encoded) for previews written from linear data.
float linearToSrgb(float x);

}  // namespace ghost
