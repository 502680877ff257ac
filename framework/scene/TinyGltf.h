// TinyGltf: the one place that configures tinygltf (private to framework/scene). Images are not decoded: only
// material factors are read, so tinygltf is built without stb_image.
#pragma once

#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>
