// TinyGltfImpl: tinygltf's implementation, compiled once for framework/scene.
#define TINYGLTF_IMPLEMENTATION
#include "scene/TinyGltf.h"
