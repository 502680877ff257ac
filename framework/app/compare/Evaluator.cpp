#include "Evaluator.h"

#include "ErrorMeasure/ErrorMeasure.h"
#include "ImageSource/ImageSource.h"

namespace ghost::compare {

namespace {
const char* kImage = "Image";
const char* kReference = "Reference";
const char* kError = "Error";
const char* kDisplay = "Display";

passes::ImageSource& source(graph::RenderGraph& g, const char* name) {
    return dynamic_cast<passes::ImageSource&>(*g.passInstance(name));
}
}  // namespace

Evaluator::Evaluator(gpu::DevicePtr device, Resolution res, float exposure) : mGraph("evaluate") {
    mGraph.addPass(kImage, "ImageSource");
    mGraph.addPass(kReference, "ImageSource");
    mGraph.addPass(kError, "ErrorMeasure");
    Properties tone;
    tone.set("exposure", exposure);
    tone.set("operator", std::string("aces"));
    tone.set("srgb", true);
    mGraph.addPass(kDisplay, "ToneMapper", tone);
    mGraph.addEdge("Image.output", "Error.input");
    mGraph.addEdge("Reference.output", "Error.reference");
    mGraph.addEdge("Image.output", "Display.input");
    mGraph.markOutput("Display.output");
    mGraph.markOutput("Error.error");
    mRunner = std::make_unique<graph::GraphRunner>(std::move(device), mGraph);
    mRunner->setResolution(res.width, res.height);
    mRunner->compile();
}

Evaluator::~Evaluator() = default;

Evaluation Evaluator::evaluate(const Image& image, const Image& reference) {
    source(mGraph, kImage).setImage(image);
    source(mGraph, kReference).setImage(reference);
    mRunner->renderFrame();
    Evaluation e;
    e.display = mRunner->readOutput("Display.output");
    e.error = mRunner->readOutput("Error.error");
    const auto m = dynamic_cast<passes::ErrorMeasure&>(*mGraph.passInstance(kError)).lastMetrics();
    e.mape = m.mape;
    e.relMse = m.relMse;
    return e;
}

Image Evaluator::display(const Image& image) {
    return evaluate(image, image).display;
}

}  // namespace ghost::compare
