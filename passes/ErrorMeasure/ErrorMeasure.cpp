#include "ErrorMeasure.h"

#include <cstring>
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

ErrorMeasure::ErrorMeasure(gpu::DevicePtr device, const Properties& props) : RenderPass(std::move(device)) {
    mReferenceFile = props.get<std::string>(kReferenceFile, mReferenceFile);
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
    if (groups != mGroups) {
        mGroups = groups;
        mPartials = mDevice->createBuffer({uint64_t(groups) * 16, gpu::MemoryType::DeviceLocal, "ErrorMeasure.partials"});
        mPartialsReadback = mDevice->createBuffer({uint64_t(groups) * 16, gpu::MemoryType::Readback, "ErrorMeasure.readback"});
    }
    gpu::ShaderVars vars(mKernel);
    bindSampled(vars, "gInput", data.texture(kInput));
    bindSampled(vars, "gReference", reference);
    vars["gError"] = data.texture(kError);
    vars["Partials"] = mPartials;
    dispatchOverOutput(ctx, data, vars);
    ctx.cmd->copyBuffer(*mPartials, *mPartialsReadback, uint64_t(groups) * 16);
    ctx.cmd->hostReadBarrier(*mPartialsReadback);
    mTracker = ctx.cmd->tracker();
    mSubmission = mTracker->submitted + 1;
    mFrame = ctx.globalFrame;
    mPixels = double(w) * h;
    mLast.valid = false;
}

ErrorMeasure::Metrics ErrorMeasure::lastMetrics() {
    if (mLast.valid || !mTracker) return mLast;
    if (mTracker->submitted < mSubmission) return mLast;  // recorded but not submitted yet
    mTracker->wait(mSubmission);
    const float* p = static_cast<const float*>(mPartialsReadback->mapped());
    double mape = 0, relMse = 0;
    for (uint32_t g = 0; g < mGroups; ++g) {
        mape += p[g * 4 + 0];
        relMse += p[g * 4 + 1];
    }
    mLast = {mape / (3.0 * mPixels), relMse / (3.0 * mPixels), mFrame, true};
    return mLast;
}

std::map<std::string, double> ErrorMeasure::metrics() {
    Metrics m = lastMetrics();
    if (!m.valid) return {};
    return {{"mape", m.mape}, {"relMSE", m.relMse}};
}

bool ErrorMeasure::renderUI(Ui& ui) {
    ui.text("reference: " + (mReferenceFile.empty() ? std::string("graph input") : mReferenceFile));
    if (mLast.valid)
        ui.text("MAPE " + std::to_string(mLast.mape) + "  relMSE " + std::to_string(mLast.relMse));
    return false;
}

Properties ErrorMeasure::properties() const {
    Properties p;
    p.set(kReferenceFile, mReferenceFile);
    return p;
}

}  // namespace ghost::passes
