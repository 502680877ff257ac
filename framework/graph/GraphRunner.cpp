#include "graph/GraphRunner.h"

#include <chrono>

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

void GraphRunner::setScene(Scene* scene) {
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
    if (mExternalLists) mDevice->waitIdle();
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
    using Clock = std::chrono::steady_clock;
    auto ms = [](Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
    auto t0 = Clock::now();
    gpu::CommandList& cmd = *mLists[mGlobalFrame % 2];
    cmd.reset();  // waits for the frame that used this list two frames ago
    auto t1 = Clock::now();
    record(cmd);
    auto t2 = Clock::now();
    mDevice->submit(cmd);
    auto t3 = Clock::now();
    if (mProfiler) mPlan->collectTimings(*mProfiler, false);
    mLastTimes = {ms(t0, t1), ms(t1, t2), ms(t2, t3), ms(t3, Clock::now())};
    ++mGlobalFrame;
}

void GraphRunner::record(gpu::CommandList& cmd) {
    RenderContext ctx;
    ctx.device = mDevice;
    ctx.cmd = &cmd;
    ctx.globalFrame = mGlobalFrame;
    ctx.seed = mSeed;
    ctx.time = mTime;
    ctx.scene = mScene;
    ctx.restartAccumulation = mRestartAccumulation;
    ctx.frame = mFrameOffset;  // execute() adds the plan's own frame count
    mRestartAccumulation = false;
    mPlan->execute(ctx, mProfiler);
}

void GraphRunner::recordFrame(gpu::CommandList& cmd) {
    mExternalLists = true;
    if (stale()) compile();
    record(cmd);
    if (mProfiler) mPlan->collectTimings(*mProfiler, false);
    ++mGlobalFrame;
}

void GraphRunner::finish() {
    for (auto& l : mLists) l->wait();
    if (mExternalLists) mDevice->waitIdle();
    if (mPlan && mProfiler) mPlan->collectTimings(*mProfiler, true);
}

Image GraphRunner::readOutput(const std::string& name) {
    if (!mPlan) compile();
    for (auto& l : mLists) l->wait();
    if (mExternalLists) mDevice->waitIdle();
    return gpu::readTextureImage(*mDevice, *mPlan->outputTexture(name));
}

}  // namespace ghost::graph
