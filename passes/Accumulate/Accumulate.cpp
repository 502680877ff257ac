#include "Accumulate.h"

namespace ghost::passes {

namespace {
const char* kInput = "input";
const char* kOutput = "output";
const char* kAccumulated = "accumulated";
const char* kMode = "mode";
const char* kFrames = "frames";
const std::vector<std::string> kModes = {"infinite", "fixed", "off"};
}  // namespace

Accumulate::Accumulate(gpu::DevicePtr device, const Properties& props)
    : RenderPass(std::move(device)), mDiscarded(mDevice, 1, "Accumulate.discarded") {
    mProperties.add(kMode, mMode, kModes, "infinite: every frame; fixed: stop after `frames`; off: pass through");
    mProperties.add(kFrames, mFrames, "frame count for mode fixed")
        .positive()
        .slider(1, 4096)
        .visibleIf([this] { return mMode == "fixed"; });
    mProperties.read(props);
    mKernel = createKernel("Accumulate.comp");
}

graph::RenderPassReflection Accumulate::reflect(const graph::CompileData&) const {
    graph::RenderPassReflection r;
    r.addInput(kInput, "this frame's estimate").texture2D();
    r.addOutput(kOutput, "the mean over the accumulated frames").texture2D().format(gpu::Format::RGBA32Float);
    r.addInternal(kAccumulated, "running mean, last frame's and this frame's")
        .texture2D()
        .format(gpu::Format::RGBA32Float)
        .flags(graph::Field::History);
    return r;
}

void Accumulate::execute(graph::RenderContext& ctx, const graph::RenderData& data) {
    if (!data.historyValid() || ctx.restartAccumulation) {
        mCount = 0;
        ctx.cmd->fillBuffer(*mDiscarded.buffer(), 0);
    }
    // How this frame combines with the mean: weight of the new sample (0 keeps the mean, 1 restarts it).
    float weight = 1.f;
    if (mMode == "infinite") weight = 1.f / float(mCount + 1);
    else if (mMode == "fixed") weight = mCount < mFrames ? 1.f / float(mCount + 1) : 0.f;
    const bool adds = weight > 0.f;

    gpu::ShaderVars vars(mKernel);
    bindSampled(vars, "gInput", data.texture(kInput));
    vars["gPrevious"] = data.historyTexture(kAccumulated);
    vars["gCurrent"] = data.texture(kAccumulated);
    vars["gOutput"] = data.texture(kOutput);
    vars["Discarded"] = mDiscarded.buffer();
    vars["pc"]["weight"] = weight;
    vars["pc"]["first"] = (mCount == 0 || mMode == "off") ? 1u : 0u;
    dispatchOverOutput(ctx, data, vars);
    mDiscarded.record(*ctx.cmd, ctx.globalFrame);
    if (adds && mMode != "off") mCount++;
}

std::map<std::string, double> Accumulate::metrics() {
    return {{"frames", double(mCount)}, {"discardedSamples", double(discardedSamples())}};
}

bool Accumulate::renderUI(Ui& ui) {
    const bool changed = RenderPass::renderUI(ui);
    ui.text("accumulated frames: " + std::to_string(mCount) + ", discarded samples: " +
            std::to_string(mDiscarded.latest().values[0]));
    return changed;
}

}  // namespace ghost::passes
