// ReportImages: the pictures of a report that are not renders: false-colour error maps (the per-pixel relative
// error |x - r| / (r + 0.01), mean over RGB, through a perceptually ordered colour map over [0, kErrorMapMax],
// with the legend as a CSS gradient of the same stops), and the two crop windows where the methods' errors
// differ most.
#pragma once

#include <string>
#include <vector>

#include "core/Image.h"

namespace ghost::compare {

constexpr float kErrorMapMax = 1.f;  // the top of the colour map: 100% relative error (and above)

// A display-referred false-colour image of an error image's alpha (ErrorMeasure's per-pixel mean).
Image falseColour(const Image& error);
// "linear-gradient(to right, #000004 0%, ...)": the colour map for a legend.
std::string colourMapCss();

struct CropWindow {
    uint32_t x = 0, y = 0, size = 0;
};
// Two square windows (side max(4, min(w, h) / 4)) on a grid of half-window steps where the mean error differs
// most between methods (with one method: where it is largest); the second does not overlap the first.
std::vector<CropWindow> chooseCrops(const std::vector<const Image*>& errors);
Image crop(const Image& image, const CropWindow& w);

}  // namespace ghost::compare
