#include "ErrorMeasure.h"

#include <filesystem>

#include "core/Image.h"

namespace ghost::passes {

namespace {
const char* kInput = "input";
const char* kReference = "reference";
const char* kError = "error";
const char* kReferenceFile = "referenceFile";
constexpr uint32_t kGroupSize = 8;
}  // namespace

ErrorMeasure::ErrorMeasure(gpu::DevicePtr device, const Properties& props)
    : RenderPass(std::move(device)), mPartials(mDevice, 1, "ErrorMeasure.partials") {
    mProperties.add(kReferenceFile, mReferenceFile,
                    "EXR of the reference, read at construction (relative to the working directory); used when "
                    "'reference' is unconnected");
    mProperties.read(props);
    if (!mReferenceFile.empty()) {
        Image ref = readExr(mReferenceFile);  // errors name the file
        gpu::TextureDesc td;
        td.width = ref.width;
        td.height = ref.height;
        td.format = gpu::Format::RGBA32Float;
        td.name = "ErrorMeasure.reference";
        mReferenceTexture = mDevice->createTexture(td);
        mDevice->upload(*mReferenceTexture, ref.rgba.data(), ref.rgba.size() * sizeof(float));
    }
    mKernel = createKernel("ErrorMeasure.comp");
}

graph::RenderPassReflection ErrorMeasure::reflect(const graph::CompileData&) const {
    graph::RenderPassReflection r;
    r.addInput(kInput, "the image to measure").texture2D();
    r.addInput(kReference, "the reference image (else referenceFile)").texture2D().flags(graph::Field::Optional);
    r.addOutput(kError, "per-pixel relative absolute error").texture2D().format(gpu::Format::RGBA32Float);
    return r;
}

void ErrorMeasure::execute(graph::RenderContext& ctx, const graph::RenderData& data) {
    gpu::TexturePtr reference = data.has(kReference) ? data.texture(kReference) : mReferenceTexture;
    if (!reference)
        fail("pass '", name(), "': no reference: connect '", kReference, "' or set property '", kReferenceFile, "'");
    const uint32_t w = data.outputWidth(), h = data.outputHeight();
    if (reference->width() != w || reference->height() != h)
        fail("pass '", name(), "': reference ", mReferenceFile.empty() ? "input" : "'" + mReferenceFile + "'", " is ",
             reference->width(), "x", reference->height(), ", the output is ", w, "x", h);
    const uint32_t groups = ((w + kGroupSize - 1) / kGroupSize) * ((h + kGroupSize - 1) / kGroupSize);
    if (groups != mPartials.count()) mPartials.resize(groups);  // a new resolution: the plan was recompiled
    gpu::ShaderVars vars(mKernel);
    bindSampled(vars, "gInput", data.texture(kInput));
    bindSampled(vars, "gReference", reference);
    vars["gError"] = data.texture(kError);
    vars["Partials"] = mPartials.buffer();
    dispatchOverOutput(ctx, data, vars);
    mPartials.record(*ctx.cmd, ctx.globalFrame);
    mPixels = double(w) * h;
}

ErrorMeasure::Metrics ErrorMeasure::reduce(const gpu::GpuReadback<Partial>::Snapshot& partials) const {
    if (!partials.valid) return {};
    double mape = 0, relMse = 0;
    for (const Partial& p : partials.values) {
        mape += p.mape;
        relMse += p.relMse;
    }
    return {mape / (3.0 * mPixels), relMse / (3.0 * mPixels), partials.tag, true};
}

std::map<std::string, double> ErrorMeasure::metrics() {
    Metrics m = lastMetrics();
    if (!m.valid) return {};
    return {{"mape", m.mape}, {"relMSE", m.relMse}};
}

bool ErrorMeasure::renderUI(Ui& ui) {
    ui.text("reference: " + (mReferenceFile.empty() ? std::string("graph input") : mReferenceFile));
    const Metrics m = reduce(mPartials.latest());  // never waits: the UI draws every frame
    if (m.valid) ui.text("MAPE " + std::to_string(m.mape) + "  relMSE " + std::to_string(m.relMse));
    return false;
}

}  // namespace ghost::passes
