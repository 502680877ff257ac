#include "Image.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>
#include <Imath/half.h>
#include <png.h>

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <map>
#include <set>

#include "Error.h"
#include "File.h"

namespace ghost {

namespace fs = std::filesystem;

namespace {

std::string channelName(const std::string& layer, const char* c) { return layer.empty() ? c : layer + "." + c; }

// Splits "layer.R" into ("layer", "R"); "R" into ("", "R").
std::pair<std::string, std::string> splitChannel(const std::string& full) {
    auto dot = full.rfind('.');
    if (dot == std::string::npos) return {"", full};
    return {full.substr(0, dot), full.substr(dot + 1)};
}

// An EXR written to memory (then published whole by writeBinaryFileAtomic).
class MemoryOStream : public Imf::OStream {
public:
    explicit MemoryOStream(const std::string& name) : Imf::OStream(name.c_str()) {}
    void write(const char c[], int n) override {
        if (mPos + size_t(n) > bytes.size()) bytes.resize(mPos + size_t(n));
        std::memcpy(bytes.data() + mPos, c, size_t(n));
        mPos += size_t(n);
    }
    uint64_t tellp() override { return mPos; }
    void seekp(uint64_t pos) override { mPos = size_t(pos); }
    std::vector<uint8_t> bytes;

private:
    size_t mPos = 0;
};

}  // namespace

void writeExr(const fs::path& path, const Image& image, ExrPixelType type, const ExrAttributes& attributes) {
    writeExr(path, std::vector<ExrLayer>{{"", &image}}, type, attributes);
}

std::vector<uint8_t> encodeExr(const fs::path& path, const std::vector<ExrLayer>& layers, ExrPixelType type,
                               const ExrAttributes& attributes) {
    if (layers.empty() || !layers[0].image) fail("EXR '", path.string(), "': nothing to write");
    const uint32_t w = layers[0].image->width, h = layers[0].image->height;
    if (w == 0 || h == 0) fail("EXR '", path.string(), "': image is empty");
    for (const auto& l : layers)
        if (!l.image || l.image->width != w || l.image->height != h)
            fail("EXR '", path.string(), "': layer '", l.name, "' has a different size than the first layer");

    const Imf::PixelType pt = type == ExrPixelType::Half ? Imf::HALF : Imf::FLOAT;
    // Half channels need half-typed memory; convert up front.
    std::vector<std::vector<Imath::half>> halves;
    Imf::Header header(static_cast<int>(w), static_cast<int>(h));
    header.compression() = Imf::ZIP_COMPRESSION;
    for (const auto& [name, value] : attributes) header.insert(name, Imf::StringAttribute(value));
    Imf::FrameBuffer fb;
    static const char* kChannels[] = {"R", "G", "B", "A"};
    for (const auto& l : layers) {
        if (type == ExrPixelType::Half) {
            halves.emplace_back(l.image->rgba.size());
            std::transform(l.image->rgba.begin(), l.image->rgba.end(), halves.back().begin(),
                           [](float f) { return Imath::half(f); });
        }
        for (int c = 0; c < 4; ++c) {
            const std::string name = channelName(l.name, kChannels[c]);
            header.channels().insert(name, Imf::Channel(pt));
            char* base = type == ExrPixelType::Half ? reinterpret_cast<char*>(halves.back().data() + c)
                                                    : reinterpret_cast<char*>(const_cast<float*>(l.image->rgba.data()) + c);
            const size_t elem = type == ExrPixelType::Half ? sizeof(Imath::half) : sizeof(float);
            fb.insert(name, Imf::Slice(pt, base, elem * 4, elem * 4 * w));
        }
    }
    MemoryOStream stream(path.string());
    try {
        Imf::OutputFile out(stream, header);
        out.setFrameBuffer(fb);
        out.writePixels(static_cast<int>(h));
    } catch (const std::exception& e) {
        fail("cannot write EXR '", path.string(), "': ", e.what());
    }
    return std::move(stream.bytes);
}

void writeExr(const fs::path& path, const std::vector<ExrLayer>& layers, ExrPixelType type,
              const ExrAttributes& attributes) {
    const std::vector<uint8_t> bytes = encodeExr(path, layers, type, attributes);
    writeBinaryFileAtomic(path, bytes.data(), bytes.size());
}

ExrAttributes readExrAttributes(const fs::path& path) {
    if (!fs::exists(path)) fail("EXR '", path.string(), "': file not found");
    try {
        Imf::InputFile in(path.c_str());
        ExrAttributes out;
        for (auto it = in.header().begin(); it != in.header().end(); ++it)
            if (const auto* s = dynamic_cast<const Imf::StringAttribute*>(&it.attribute())) out[it.name()] = s->value();
        return out;
    } catch (const std::exception& e) {
        fail("EXR '", path.string(), "': not a readable OpenEXR file (", e.what(), ")");
    }
}

std::vector<std::string> listExrLayers(const fs::path& path) {
    if (!fs::exists(path)) fail("EXR '", path.string(), "': file not found");
    try {
        Imf::InputFile in(path.c_str());
        std::set<std::string> names;
        for (auto it = in.header().channels().begin(); it != in.header().channels().end(); ++it)
            names.insert(splitChannel(it.name()).first);
        return {names.begin(), names.end()};
    } catch (const std::exception& e) {
        fail("EXR '", path.string(), "': not a readable OpenEXR file (", e.what(), ")");
    }
}

Image readExr(const fs::path& path, const std::string& layer) {
    if (!fs::exists(path)) fail("EXR '", path.string(), "': file not found");
    if (!fs::is_regular_file(path)) fail("EXR '", path.string(), "': not a regular file");
    try {
        Imf::InputFile in(path.c_str());
        const Imath::Box2i dw = in.header().dataWindow();
        const int w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
        if (w <= 0 || h <= 0) fail("EXR '", path.string(), "': empty data window");

        // Which of R, G, B, A (or Y, or a single channel) does this layer have?
        std::map<std::string, std::string> present;  // short name -> full name
        std::set<std::string> layers;
        for (auto it = in.header().channels().begin(); it != in.header().channels().end(); ++it) {
            auto [l, c] = splitChannel(it.name());
            layers.insert(l);
            if (l == layer) present[c] = it.name();
        }
        if (present.empty()) {
            std::string list;
            for (const auto& l : layers) list += (list.empty() ? "" : ", ") + (l.empty() ? "<default>" : "'" + l + "'");
            fail("EXR '", path.string(), "': no layer '", layer.empty() ? "<default>" : layer, "' (layers: ", list, ")");
        }

        Image img(static_cast<uint32_t>(w), static_cast<uint32_t>(h), 0.f);
        Imf::FrameBuffer fb;
        // The slice base is offset so that data-window coordinates land at (0,0) of our buffer.
        auto sliceAt = [&](int c) {
            char* base = reinterpret_cast<char*>(img.rgba.data() + c) -
                         (ptrdiff_t(dw.min.x) + ptrdiff_t(dw.min.y) * w) * ptrdiff_t(4 * sizeof(float));
            return base;
        };
        static const char* kChannels[] = {"R", "G", "B", "A"};
        bool rgb = present.count("R") || present.count("G") || present.count("B");
        if (rgb) {
            for (int c = 0; c < 3; ++c) {
                auto it = present.find(kChannels[c]);
                if (it != present.end())
                    fb.insert(it->second, Imf::Slice(Imf::FLOAT, sliceAt(c), sizeof(float) * 4, sizeof(float) * 4 * w));
            }
        } else {
            // Single-channel layer: Y if present, else the first channel; replicated below.
            std::string full = present.count("Y") ? present["Y"] : present.begin()->second;
            fb.insert(full, Imf::Slice(Imf::FLOAT, sliceAt(0), sizeof(float) * 4, sizeof(float) * 4 * w));
        }
        fb.insert(present.count("A") ? present["A"] : channelName(layer, "A"),
                  Imf::Slice(Imf::FLOAT, sliceAt(3), sizeof(float) * 4, sizeof(float) * 4 * w, 1, 1, 1.0));
        in.setFrameBuffer(fb);
        in.readPixels(dw.min.y, dw.max.y);
        if (!rgb)
            for (size_t i = 0; i < img.rgba.size(); i += 4) img.rgba[i + 1] = img.rgba[i + 2] = img.rgba[i];
        return img;
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        fail("EXR '", path.string(), "': not a readable OpenEXR file (", e.what(), ")");
    }
}

void writePngRgba8(const fs::path& path, uint32_t width, uint32_t height, const uint8_t* rgba) {
    writeFileAtomic(path, [&](const fs::path& tmp) {
        FILE* f = std::fopen(tmp.c_str(), "wb");
        if (!f) fail("cannot write PNG '", path.string(), "': ", std::strerror(errno));
        png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
        png_infop info = png ? png_create_info_struct(png) : nullptr;
        if (!png || !info || setjmp(png_jmpbuf(png))) {
            png_destroy_write_struct(&png, &info);
            std::fclose(f);
            fail("cannot write PNG '", path.string(), "'");
        }
        png_init_io(png, f);
        png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
                     PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
        png_write_info(png, info);
        for (uint32_t y = 0; y < height; ++y) png_write_row(png, const_cast<png_bytep>(rgba + size_t(y) * width * 4));
        png_write_end(png, nullptr);
        png_destroy_write_struct(&png, &info);
        if (std::fclose(f) != 0) fail("cannot write PNG '", path.string(), "' (disk full?)");
    });
}

void writePng(const fs::path& path, const Image& image) {
    std::vector<uint8_t> bytes(image.rgba.size());
    for (size_t i = 0; i < bytes.size(); ++i) {
        float v = image.rgba[i];
        v = std::isfinite(v) ? std::clamp(v, 0.f, 1.f) : 0.f;
        bytes[i] = static_cast<uint8_t>(std::lround(v * 255.f));
    }
    writePngRgba8(path, image.width, image.height, bytes.data());
}

float linearToSrgb(float x) {
    x = std::clamp(x, 0.f, 1.f);
    return x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.f / 2.4f) - 0.055f;
}

}  // namespace ghost
