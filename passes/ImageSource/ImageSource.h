// ImageSource: feeds an image from the CPU into a graph, so graphs can measure and display images that were not
// rendered by this graph (ghost-compare's evaluation graph: a method's frame and its reference through
// ErrorMeasure and ToneMapper). The image is an EXR file (property `file`) or set in code (setImage); it must
// have the output resolution. It is uploaded every frame (a staging copy: meant for small images and few frames).
//
// Outputs:    output   rgba32f, output resolution: the image
// Properties: declared in ImageSource.cpp; README "Pass reference" (ghost-render --list-passes --properties).
#pragma once

#include "core/Image.h"
#include "graph/RenderPass.h"

namespace ghost::passes {

class ImageSource : public graph::RenderPass {
public:
    ImageSource(gpu::DevicePtr device, const Properties& props);
    std::string type() const override { return "ImageSource"; }
    graph::RenderPassReflection reflect(const graph::CompileData& data) const override;
    void execute(graph::RenderContext& ctx, const graph::RenderData& data) override;

    // The image the next frames output.
    void setImage(Image image);
    const Image& image() const { return mImage; }

private:
    std::string mFile;
    Image mImage;
};

}  // namespace ghost::passes
