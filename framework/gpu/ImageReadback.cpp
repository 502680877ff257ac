#include "gpu/ImageReadback.h"

#include <Imath/half.h>

#include <cstring>

#include "core/Error.h"

namespace ghost::gpu {

Image readTextureImage(Device& device, Texture& texture) {
    if (texture.type() != TextureType::Texture2D) fail("texture '", texture.name(), "': only 2D textures become images");
    auto bytes = device.readback(texture);
    const uint32_t w = texture.width(), h = texture.height(), channels = formatChannels(texture.format());
    Image img(w, h, 0.f);
    for (size_t i = 0; i < size_t(w) * h; ++i) {
        float* dst = &img.rgba[i * 4];
        dst[3] = 1.f;
        const uint8_t* src = bytes.data() + i * formatBytes(texture.format());
        for (uint32_t c = 0; c < channels; ++c) {
            float v = 0.f;
            switch (texture.format()) {
                case Format::R32Float: case Format::RG32Float: case Format::RGBA32Float:
                    std::memcpy(&v, src + c * 4, 4);
                    break;
                case Format::R16Float: case Format::RGBA16Float: {
                    Imath::half hv;
                    uint16_t bits;
                    std::memcpy(&bits, src + c * 2, 2);
                    hv.setBits(bits);
                    v = float(hv);
                    break;
                }
                case Format::R8Unorm: case Format::RGBA8Unorm: v = float(src[c]) / 255.f; break;
                case Format::R32Uint: case Format::RG32Uint: case Format::RGBA32Uint: {
                    uint32_t u;
                    std::memcpy(&u, src + c * 4, 4);
                    v = float(u);
                    break;
                }
            }
            dst[c] = v;
        }
    }
    return img;
}

}  // namespace ghost::gpu
