#include "graph/GraphRunner.h"

namespace ghost::graph {

GraphRunner::GraphRunner(gpu::DevicePtr device, RenderGraph& graph, Profiler* profiler)
    : mDevice(std::move(device)), mGraph(graph), mProfiler(profiler) {
    mLists[0] = mDevice->createCommandList(graph.name() + ".frame0");
    mLists[1] = mDevice->createCommandList(graph.name() + ".frame1");
}

GraphRunner::~GraphRunner() {
    for (auto& l : mLists) l->wait();
}

void GraphRunner::setResolution(uint32_t width, uint32_t height) {
    if (width == mWidth && height == mHeight) return;
    mWidth = width;
    mHeight = height;
}

void GraphRunner::setScene(scene::Scene* scene) {
    if (scene == mScene) return;
    mScene = scene;
    mSceneChanged = true;
}

void GraphRunner::resetHistory() {
    if (mPlan) mPlan->resetHistory();
}

bool GraphRunner::stale() const {
    return !mPlan || mPlan->graphVersion() != mGraph.version() || mPlan->width() != mWidth ||
           mPlan->height() != mHeight || mSceneChanged;
}

ExecutionPlan& GraphRunner::compile() {
    // In-flight frames may still use the old plan's resources.
    for (auto& l : mLists) l->wait();
    if (mPlan && mProfiler) mPlan->collectTimings(*mProfiler, true);
    mPlan.reset();
    CompileOptions opts;
    opts.width = mWidth;
    opts.height = mHeight;
    opts.scene = mScene;
    mPlan = compileGraph(mGraph, mDevice, opts);
    mSceneChanged = false;
    return *mPlan;
}

void GraphRunner::renderFrame() {
    if (stale()) compile();
    gpu::CommandList& cmd = *mLists[mGlobalFrame % 2];
    cmd.reset();  // waits for the frame that used this list two frames ago
    RenderContext ctx;
    ctx.device = mDevice;
    ctx.cmd = &cmd;
    ctx.globalFrame = mGlobalFrame;
    ctx.seed = mSeed;
    ctx.time = mTime;
    ctx.scene = mScene;
    mPlan->execute(ctx, mProfiler);
    mDevice->submit(cmd);
    if (mProfiler) mPlan->collectTimings(*mProfiler, false);
    ++mGlobalFrame;
}

void GraphRunner::finish() {
    for (auto& l : mLists) l->wait();
    if (mPlan && mProfiler) mPlan->collectTimings(*mProfiler, true);
}

Image GraphRunner::readOutput(const std::string& name) {
    if (!mPlan) compile();
    for (auto& l : mLists) l->wait();
    return gpu::readTextureImage(*mDevice, *mPlan->outputTexture(name));
}

}  // namespace ghost::graph
