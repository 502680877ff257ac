#include "Accumulate.h"

#include <cstring>

namespace ghost::passes {

namespace {
const char* kInput = "input";
const char* kOutput = "output";
const char* kAccumulated = "accumulated";
const char* kMode = "mode";
const char* kFrames = "frames";
const std::vector<std::string> kModes = {"infinite", "fixed", "off"};
}  // namespace

Accumulate::Accumulate(gpu::DevicePtr device, const Properties& props) : RenderPass(std::move(device)) {
    mMode = props.get<std::string>(kMode, mMode);
    mFrames = props.get<uint32_t>(kFrames, mFrames);
    if (std::find(kModes.begin(), kModes.end(), mMode) == kModes.end())
        fail("property '", kMode, "': expected infinite, fixed or off, got \"", mMode, "\"");
    if (mFrames == 0) fail("property '", kFrames, "': expected a positive integer, got 0");
    mKernel = createKernel("Accumulate.comp");
    mDiscarded = mDevice->createBuffer({4, gpu::MemoryType::DeviceLocal, "Accumulate.discarded"});
    mDiscardedReadback = mDevice->createBuffer({4, gpu::MemoryType::Readback, "Accumulate.discarded.readback"});
    std::memset(mDiscardedReadback->mapped(), 0, 4);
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
    if (!data.historyValid()) {
        mCount = 0;
        ctx.cmd->fillBuffer(*mDiscarded, 0);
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
    vars["Discarded"] = mDiscarded;
    vars["pc"]["weight"] = weight;
    vars["pc"]["first"] = (mCount == 0 || mMode == "off") ? 1u : 0u;
    dispatchOverOutput(ctx, data, vars);
    ctx.cmd->copyBuffer(*mDiscarded, *mDiscardedReadback, 4);
    ctx.cmd->hostReadBarrier(*mDiscardedReadback);
    mTracker = ctx.cmd->tracker();
    mReadbackSubmission = mTracker->submitted + 1;
    if (adds && mMode != "off") mCount++;
}

uint64_t Accumulate::discardedSamples() const {
    if (mTracker) mTracker->wait(std::min(mReadbackSubmission, mTracker->submitted));
    uint32_t v = 0;
    std::memcpy(&v, mDiscardedReadback->mapped(), 4);
    return v;
}

bool Accumulate::renderUI(Ui& ui) {
    bool changed = ui.combo(kMode, mMode, kModes);
    int frames = int(mFrames);
    if (mMode == "fixed" && ui.sliderInt(kFrames, frames, 1, 4096)) mFrames = uint32_t(frames), changed = true;
    ui.text("accumulated frames: " + std::to_string(mCount));
    return changed;
}

Properties Accumulate::properties() const {
    Properties p;
    p.set(kMode, mMode);
    p.set(kFrames, mFrames);
    return p;
}

}  // namespace ghost::passes
