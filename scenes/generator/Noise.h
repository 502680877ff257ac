// Noise: deterministic 3D gradient noise and fBm for the procedural volumes (integer hashing only, so every
// platform and build produces the same files from the same seed).
#pragma once

#include <cstdint>

#include "scene/Math.h"

namespace ghost::gen {

// Gradient noise in about [-1, 1].
float gradientNoise(float3 p, uint32_t seed);
// Sum of `octaves` gradient-noise octaves (lacunarity 2, gain 0.5), normalized to about [-1, 1].
float fbm(float3 p, int octaves, uint32_t seed);
// Uniform float in [0, 1) from an integer key.
float hashToUnit(uint32_t a, uint32_t b = 0, uint32_t c = 0);

}  // namespace ghost::gen
