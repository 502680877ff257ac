#include "graph/ExecutionPlan.h"

#include <chrono>
#include <cmath>
#include <sstream>

namespace ghost::graph {

const char* hazardName(HazardKind k) {
    switch (k) {
        case HazardKind::ReadAfterWrite: return "read-after-write";
        case HazardKind::WriteAfterRead: return "write-after-read";
        case HazardKind::WriteAfterWrite: return "write-after-write";
    }
    return "?";
}

ExecutionPlan::ExecutionPlan(gpu::DevicePtr device, std::string graphName, uint64_t graphVersion, uint32_t width,
                             uint32_t height)
    : mDevice(std::move(device)), mGraphName(std::move(graphName)), mGraphVersion(graphVersion), mWidth(width),
      mHeight(height) {}

void ExecutionPlan::createTimer() {
    mTimer = std::make_unique<gpu::GpuTimer>(mDevice, uint32_t(std::max<size_t>(1, mPasses.size())), 4);
}

std::string ExecutionPlan::eventName(const std::string& graph, const std::string& pass, const char* kind) {
    return "/frame/" + graph + "/" + pass + "/" + kind;
}

void ExecutionPlan::clear(gpu::CommandList& cmd, PlannedResource& r, int copy) {
    if (r.textures[copy]) {
        if (gpu::formatIsFloat(r.format)) cmd.clearTexture(*r.textures[copy], {0, 0, 0, 0});
        else cmd.clearTextureUint(*r.textures[copy], {0, 0, 0, 0});
    }
    if (r.buffers[copy]) cmd.fillBuffer(*r.buffers[copy], 0);
}

// History pairs swap, so [0] is this frame's copy and [1] last frame's. New resources hold garbage: they are zeroed
// once, so a pass that reads history or an optional input never sees NaN; after a reset, last frame's copies are
// zeroed again, so a history input with invalid history reads zeros rather than the frames before the cut.
void ExecutionPlan::beginFrameResources(gpu::CommandList& cmd) {
    for (auto& r : mResources)
        if (r.history) {
            std::swap(r.textures[0], r.textures[1]);
            std::swap(r.buffers[0], r.buffers[1]);
        }
    for (auto& r : mResources)
        for (int copy = 0; copy < 2; ++copy)
            if (!mCleared || (copy == 1 && r.history && !mHistoryValid)) clear(cmd, r, copy);
    mCleared = true;
}

void ExecutionPlan::execute(RenderContext& ctx, Profiler* profiler) {
    gpu::CommandList& cmd = *ctx.cmd;
    beginFrameResources(cmd);
    ctx.frame += mFrame;  // the caller's frame offset (0 unless set) plus this plan's frames
    mTimer->beginFrame(cmd);
    mTimerFrameToGlobal[mTimerFrames % kFrameRing] = ctx.globalFrame;
    mTimerFrameCpuStartUs[mTimerFrames % kFrameRing] = profiler ? profiler->nowUs() : 0.0;
    ++mTimerFrames;
    for (const auto& pp : mPasses) {
        RenderData data(pp.name, mWidth, mHeight, mHistoryValid);
        for (const auto& b : pp.bindings) {
            const auto& r = mResources[b.resource];
            RenderData::Entry e;
            e.texture = r.textures[b.previousFrame ? 1 : 0];
            e.buffer = r.buffers[b.previousFrame ? 1 : 0];
            if (r.history && !b.previousFrame) {
                e.historyTexture = r.textures[1];
                e.historyBuffer = r.buffers[1];
            }
            data.set(b.field, std::move(e));
        }
        cmd.beginLabel(pp.name);
        mTimer->begin(cmd, pp.timerScope);
        const double t0 = profiler ? profiler->nowUs() : 0.0;
        pp.pass->execute(ctx, data);
        mTimer->end(cmd, pp.timerScope);
        cmd.endLabel();
        if (profiler) {
            const double t1 = profiler->nowUs();
            profiler->record(eventName(mGraphName, pp.name, "cpu_time"), ctx.globalFrame, (t1 - t0) * 1e-3);
            profiler->traceSpan(pp.name, "CPU (recording)", t0, t1 - t0, ctx.globalFrame);
        }
    }
    mTimer->endFrame(cmd);
    mHistoryValid = true;
    ++mFrame;
}

void ExecutionPlan::collectTimings(Profiler& profiler, bool wait) {
    auto frames = wait ? mTimer->flush() : mTimer->collect();
    for (const auto& f : frames) {
        const uint64_t global = mTimerFrameToGlobal[f.frame % kFrameRing];
        double total = 0;
        bool any = false;
        for (const auto& pp : mPasses) {
            double ms = f.ms[pp.timerScope];
            if (std::isnan(ms)) continue;
            profiler.record(eventName(mGraphName, pp.name, "gpu_time"), global, ms);
            // GPU spans are placed at the frame's CPU start: the two clocks are not calibrated against each other.
            profiler.traceSpan(pp.name, "GPU", mTimerFrameCpuStartUs[f.frame % kFrameRing] + f.startMs[pp.timerScope] * 1e3,
                               ms * 1e3, global);
            total += ms;
            any = true;
        }
        if (any) profiler.record("/frame/" + mGraphName + "/gpu_time", global, total);
    }
}

gpu::TexturePtr ExecutionPlan::outputTexture(const std::string& name) const {
    for (size_t i = 0; i < mOutputNames.size(); ++i)
        if (mOutputNames[i] == name) return mResources[mOutputResources[i]].textures[0];
    std::string list;
    for (const auto& n : mOutputNames) list += (list.empty() ? "" : ", ") + n;
    fail("graph '", mGraphName, "': '", name, "' is not a marked output (outputs: ", list.empty() ? "none" : list, ")");
}

gpu::TexturePtr ExecutionPlan::fieldTexture(const std::string& name) const {
    for (const auto& pp : mPasses)
        for (const auto& b : pp.bindings)
            if (pp.name + "." + b.field == name) return mResources[b.resource].textures[b.previousFrame ? 1 : 0];
    return nullptr;
}

std::string ExecutionPlan::describe() const {
    std::ostringstream os;
    os << "plan for graph '" << mGraphName << "' at " << mWidth << "x" << mHeight << ": " << mPasses.size()
       << " passes, " << mResources.size() << " resources\n";
    for (size_t i = 0; i < mPasses.size(); ++i) {
        const auto& pp = mPasses[i];
        os << "  " << i << ". " << pp.name << " (" << pp.type << "), timer slot " << pp.timerScope << "\n";
        for (const auto& b : pp.bindings)
            os << "       " << b.field << (b.reads ? " r" : "") << (b.writes ? " w" : "") << " -> "
               << mResources[b.resource].name << (b.previousFrame ? " (last frame's copy)" : "") << "\n";
        for (const auto& h : pp.hazards)
            os << "       barrier: " << hazardName(h.kind) << " on " << mResources[h.resource].name << " after "
               << mPasses[h.earlierPass].name << "\n";
    }
    for (const auto& r : mResources) {
        os << "  resource " << r.name << ": " << resourceKindName(r.kind);
        if (r.kind == ResourceKind::Buffer) os << " " << r.extent.bytes << " bytes";
        else os << " " << r.extent.width << "x" << r.extent.height << (r.kind == ResourceKind::Texture3D ? "x" + std::to_string(r.extent.depth) : "") << " " << gpu::formatName(r.format);
        os << ", passes " << r.firstUse << ".." << r.lastUse << (r.history ? ", history pair" : "")
           << (r.persistent ? ", persistent" : "") << "\n";
    }
    for (const auto& h : mHistoryEdges)
        os << "  history edge " << h.from << " -> " << h.to << " (last frame's copy)\n";
    if (!mCulled.empty()) {
        os << "  culled (no marked output needs them):";
        for (const auto& c : mCulled) os << " " << c;
        os << "\n";
    }
    return os.str();
}

}  // namespace ghost::graph
