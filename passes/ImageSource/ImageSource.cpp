#include "ImageSource.h"

namespace ghost::passes {

namespace {
const char* kOutput = "output";
const char* kFile = "file";
}  // namespace

ImageSource::ImageSource(gpu::DevicePtr device, const Properties& props) : RenderPass(std::move(device)) {
    mProperties.add(kFile, mFile,
                    "EXR to output, read at construction (relative to the working directory); \"\": set in code");
    mProperties.read(props);
    if (!mFile.empty()) mImage = readExr(mFile);  // errors name the file
}

graph::RenderPassReflection ImageSource::reflect(const graph::CompileData&) const {
    graph::RenderPassReflection r;
    r.addOutput(kOutput, "the image").texture2D().format(gpu::Format::RGBA32Float);
    return r;
}

void ImageSource::setImage(Image image) {
    mImage = std::move(image);
}

void ImageSource::execute(graph::RenderContext& ctx, const graph::RenderData& data) {
    const uint32_t w = data.outputWidth(), h = data.outputHeight();
    if (mImage.empty()) fail("pass '", name(), "': no image: set property '", kFile, "' or call setImage");
    if (mImage.width != w || mImage.height != h)
        fail("pass '", name(), "': image ", mFile.empty() ? "" : "'" + mFile + "' ", "is ", mImage.width, "x",
             mImage.height, ", the output is ", w, "x", h);
    ctx.cmd->uploadTexture(*data.texture(kOutput), mImage.rgba.data(), mImage.rgba.size() * sizeof(float));
}

}  // namespace ghost::passes
