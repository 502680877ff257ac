#include "ReportImages.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace ghost::compare {

namespace {

// Stops of matplotlib's "inferno" colour map at 0, 1/8, ..., 1 (sRGB, 0..255).
constexpr std::array<std::array<int, 3>, 9> kStops = {{{0, 0, 4},
                                                       {31, 12, 72},
                                                       {85, 15, 109},
                                                       {136, 34, 106},
                                                       {186, 54, 85},
                                                       {227, 89, 51},
                                                       {249, 140, 10},
                                                       {249, 201, 50},
                                                       {252, 255, 164}}};

double tileMean(const Image& e, uint32_t x0, uint32_t y0, uint32_t s) {
    double sum = 0;
    for (uint32_t y = y0; y < y0 + s; ++y)
        for (uint32_t x = x0; x < x0 + s; ++x) sum += e.pixel(x, y)[3];
    return sum / double(s * s);
}

bool overlaps(const CropWindow& a, const CropWindow& b) {
    return a.x < b.x + b.size && b.x < a.x + a.size && a.y < b.y + b.size && b.y < a.y + a.size;
}

}  // namespace

Image falseColour(const Image& error) {
    Image out(error.width, error.height, 1.f);
    for (uint32_t y = 0; y < error.height; ++y)
        for (uint32_t x = 0; x < error.width; ++x) {
            float v = error.pixel(x, y)[3] / kErrorMapMax;
            v = std::isfinite(v) ? std::clamp(v, 0.f, 1.f) : 1.f;
            const float t = v * float(kStops.size() - 1);
            const size_t i = std::min(size_t(t), kStops.size() - 2);
            const float f = t - float(i);
            float* p = out.pixel(x, y);
            for (int c = 0; c < 3; ++c) p[c] = ((1.f - f) * kStops[i][c] + f * kStops[i + 1][c]) / 255.f;
        }
    return out;
}

std::string colourMapCss() {
    std::string css = "linear-gradient(to right";
    for (size_t i = 0; i < kStops.size(); ++i) {
        char buf[40];
        std::snprintf(buf, sizeof(buf), ", #%02x%02x%02x %d%%", kStops[i][0], kStops[i][1], kStops[i][2],
                      int(100 * i / (kStops.size() - 1)));
        css += buf;
    }
    return css + ")";
}

std::vector<CropWindow> chooseCrops(const std::vector<const Image*>& errors) {
    if (errors.empty()) return {};
    const uint32_t w = errors[0]->width, h = errors[0]->height;
    const uint32_t s = std::min({std::max(4u, std::min(w, h) / 4), w, h});
    const uint32_t step = std::max(1u, s / 2);
    struct Scored {
        CropWindow win;
        double score;
    };
    std::vector<Scored> tiles;
    for (uint32_t y = 0; y + s <= h; y += step)
        for (uint32_t x = 0; x + s <= w; x += step) {
            double lo = 1e300, hi = -1e300;
            for (const Image* e : errors) {
                const double m = tileMean(*e, x, y, s);
                lo = std::min(lo, m);
                hi = std::max(hi, m);
            }
            tiles.push_back({{x, y, s}, errors.size() > 1 ? hi - lo : hi});
        }
    std::stable_sort(tiles.begin(), tiles.end(), [](const Scored& a, const Scored& b) { return a.score > b.score; });
    std::vector<CropWindow> out{tiles.front().win};
    for (const auto& t : tiles)
        if (!overlaps(t.win, out[0])) {
            out.push_back(t.win);
            break;
        }
    if (out.size() < 2) out.push_back(tiles.size() > 1 ? tiles[1].win : tiles[0].win);
    return out;
}

Image crop(const Image& image, const CropWindow& w) {
    Image out(w.size, w.size);
    for (uint32_t y = 0; y < w.size; ++y)
        for (uint32_t x = 0; x < w.size; ++x) std::copy_n(image.pixel(w.x + x, w.y + y), 4, out.pixel(x, y));
    return out;
}

}  // namespace ghost::compare
