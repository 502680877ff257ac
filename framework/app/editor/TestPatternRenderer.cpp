// TestPatternRenderer: TestPattern.comp as an editor renderer (see TestPatternRenderer.h).
#include "editor/TestPatternRenderer.h"

#include <cmath>
#include <filesystem>

#include "core/Ui.h"
#include "editor/ScopeTimer.h"

namespace ghost::editor {

namespace {

using V3 = std::array<float, 3>;
V3 sub(V3 a, V3 b) {
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
V3 cross(V3 a, V3 b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
V3 normalize(V3 a) {
    const float l = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    return l > 0.f ? V3{a[0] / l, a[1] / l, a[2] / l} : V3{0.f, 0.f, -1.f};
}

}  // namespace

TestPatternRenderer::TestPatternRenderer(gpu::DevicePtr device, std::string name, int palette)
    : mDevice(std::move(device)), mName(std::move(name)), mPalette(palette) {}

std::string TestPatternRenderer::description() const {
    return mPalette == 0 ? "procedural test pattern: warm palette, checkerboard"
                         : "procedural test pattern: cool palette, rings";
}

void TestPatternRenderer::activate() {
    if (mPipeline) return;
    gpu::ShaderSource src;
    src.file = std::filesystem::path(GHOST_SOURCE_DIR) / "framework/app/editor/TestPattern.comp";
    src.defines = {{"PALETTE", std::to_string(mPalette)}};
    mPipeline = gpu::ComputePipeline::create(mDevice, src, mName);
}

void TestPatternRenderer::resize(uint32_t width, uint32_t height) {
    if (mOutput && mOutput->width() == width && mOutput->height() == height) return;
    gpu::TextureDesc td;
    td.width = width;
    td.height = height;
    td.format = gpu::Format::RGBA8Unorm;
    td.name = mName + ".output";
    mOutput = mDevice->createTexture(td);
}

std::shared_ptr<gpu::Texture> TestPatternRenderer::render(gpu::CommandList& cmd, const FrameContext& ctx) {
    if (!mPipeline) activate();
    GHOST_ASSERT(mOutput, "TestPatternRenderer::render before resize");
    const CameraState& cam = ctx.camera;
    const V3 forward = normalize(sub(cam.target, cam.position));
    const V3 right = normalize(cross(forward, cam.up));
    const V3 up = cross(right, forward);
    const float tanHalf = std::tan(cam.fovYDegrees * 0.5f * 3.14159265f / 180.f);
    const float time = mAnimate ? float(ctx.timeSeconds) * mTimeScale : 0.f;

    gpu::ShaderVars vars(mPipeline);
    vars["gOutput"] = mOutput;
    vars["pc"]["camPos"] = std::array<float, 4>{cam.position[0], cam.position[1], cam.position[2], 0.f};
    vars["pc"]["camForward"] = std::array<float, 4>{forward[0], forward[1], forward[2], tanHalf};
    vars["pc"]["camRight"] = std::array<float, 4>{right[0], right[1], right[2], 0.f};
    vars["pc"]["camUp"] = std::array<float, 4>{up[0], up[1], up[2], 0.f};
    vars["pc"]["size"] = std::array<uint32_t, 2>{mOutput->width(), mOutput->height()};
    vars["pc"]["time"] = time;
    vars["pc"]["frame"] = uint32_t(ctx.frameIndex);
    if (ctx.timer) ctx.timer->begin(cmd, "TestPattern");
    cmd.beginLabel(mName + "/TestPattern");
    cmd.dispatchThreads(vars, mOutput->width(), mOutput->height());
    cmd.endLabel();
    if (ctx.timer) ctx.timer->end(cmd, "TestPattern");
    return mOutput;
}

void TestPatternRenderer::renderUI(Ui& ui) {
    ui.text(description());
    ui.checkbox("animate", mAnimate);
    ui.sliderFloat("time scale", mTimeScale, 0.f, 4.f);
}

}  // namespace ghost::editor
