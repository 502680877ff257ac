// Noise: Perlin-style gradient noise over an integer hash lattice.
#include "Noise.h"

#include <cmath>

namespace ghost::gen {

namespace {

uint32_t hash(uint32_t x) {
    // A 32-bit integer mixer (lowbias32-style constants).
    x ^= x >> 16;
    x *= 0x7feb352dU;
    x ^= x >> 15;
    x *= 0x846ca68bU;
    x ^= x >> 16;
    return x;
}

uint32_t hash3(int32_t x, int32_t y, int32_t z, uint32_t seed) {
    return hash(uint32_t(x) * 0x8da6b343U ^ hash(uint32_t(y) * 0xd8163841U ^ hash(uint32_t(z) * 0xcb1ab31fU ^ seed)));
}

// One of 12 edge-centre gradients of a cube, picked by the hash.
float gradDot(uint32_t h, float x, float y, float z) {
    switch (h % 12) {
    case 0: return x + y;
    case 1: return -x + y;
    case 2: return x - y;
    case 3: return -x - y;
    case 4: return x + z;
    case 5: return -x + z;
    case 6: return x - z;
    case 7: return -x - z;
    case 8: return y + z;
    case 9: return -y + z;
    case 10: return y - z;
    default: return -y - z;
    }
}

float fade(float t) { return t * t * t * (t * (t * 6 - 15) + 10); }
float mix(float a, float b, float t) { return a + (b - a) * t; }

}  // namespace

float hashToUnit(uint32_t a, uint32_t b, uint32_t c) {
    return float(hash(a ^ hash(b ^ hash(c + 0x9e3779b9U))) >> 8) * (1.f / 16777216.f);
}

float gradientNoise(float3 p, uint32_t seed) {
    const float fx = std::floor(p.x), fy = std::floor(p.y), fz = std::floor(p.z);
    const int32_t x = int32_t(fx), y = int32_t(fy), z = int32_t(fz);
    const float dx = p.x - fx, dy = p.y - fy, dz = p.z - fz;
    const float u = fade(dx), v = fade(dy), w = fade(dz);
    auto g = [&](int i, int j, int k) { return gradDot(hash3(x + i, y + j, z + k, seed), dx - i, dy - j, dz - k); };
    const float x00 = mix(g(0, 0, 0), g(1, 0, 0), u), x10 = mix(g(0, 1, 0), g(1, 1, 0), u);
    const float x01 = mix(g(0, 0, 1), g(1, 0, 1), u), x11 = mix(g(0, 1, 1), g(1, 1, 1), u);
    return mix(mix(x00, x10, v), mix(x01, x11, v), w);
}

float fbm(float3 p, int octaves, uint32_t seed) {
    float sum = 0, amp = 1, norm = 0;
    for (int i = 0; i < octaves; ++i) {
        sum += amp * gradientNoise(p, seed + uint32_t(i) * 101u);
        norm += amp;
        amp *= 0.5f;
        p = p * 2.f + float3{17.3f, 5.1f, 9.7f};
    }
    return sum / norm;
}

}  // namespace ghost::gen
