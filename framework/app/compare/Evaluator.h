// Evaluator: measures and displays images through a small graph of built-in passes, so the numbers and colours
// in a report are those of the framework's own passes: ImageSource (the frame) and ImageSource (the reference)
// -> ErrorMeasure (MAPE, relMSE, per-pixel error), and the frame -> ToneMapper (ACES, sRGB, the report's
// exposure), the tone mapping the editor shows.
#pragma once

#include <memory>

#include "core/Cli.h"
#include "core/Image.h"
#include "graph/GraphRunner.h"
#include "graph/RenderGraph.h"

namespace ghost::compare {

struct Evaluation {
    double mape = 0, relMse = 0;
    Image display;  // tone-mapped, display-referred (8-bit values as floats in [0, 1])
    Image error;    // per-pixel |x - r| / (r + 0.01) per channel; alpha: the mean over RGB
};

class Evaluator {
public:
    Evaluator(gpu::DevicePtr device, Resolution res, float exposure);
    ~Evaluator();
    Evaluation evaluate(const Image& image, const Image& reference);
    // The tone-mapped image alone (for the reference itself).
    Image display(const Image& image);

private:
    graph::RenderGraph mGraph;
    std::unique_ptr<graph::GraphRunner> mRunner;
};

}  // namespace ghost::compare
