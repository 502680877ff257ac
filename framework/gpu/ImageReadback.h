// ImageReadback: a 2D texture read back into a float RGBA ghost::Image, whatever its format (single- and
// two-channel formats fill R (and G); missing alpha is 1; integer formats convert to float).
#pragma once

#include "core/Image.h"
#include "gpu/Device.h"
#include "gpu/Texture.h"

namespace ghost::gpu {

Image readTextureImage(Device& device, Texture& texture);

}  // namespace ghost::gpu
