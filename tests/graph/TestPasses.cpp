#include "TestPasses.h"

#include <filesystem>

namespace ghost::test {

namespace {

gpu::ComputePipelinePtr testKernel(const gpu::DevicePtr& device, const std::string& file) {
    return gpu::ComputePipeline::create(device,
                                        {std::filesystem::path(GHOST_SOURCE_DIR) / "tests/graph/kernels" / file});
}

class Probe : public graph::RenderPass {
public:
    Probe(gpu::DevicePtr device, const Properties& props) : RenderPass(std::move(device)), mProps(props) {
        mInputs = props.get<std::vector<std::string>>("inputs", {});
        mOutputs = props.get<std::vector<std::string>>("outputs", {});
        std::string fmt = props.get<std::string>("format", "rgba32f");
        if (!gpu::parseFormat(fmt, mFormat)) fail("property 'format': unknown format '", fmt, "'");
        mBuffer = props.get<std::string>("kind", "texture2D") == "buffer";
        mSideEffects = props.get<bool>("sideEffects", false);
    }
    std::string type() const override { return "Probe"; }
    graph::RenderPassReflection reflect(const graph::CompileData&) const override {
        graph::RenderPassReflection r;
        for (auto name : mInputs) {
            bool optional = !name.empty() && name.back() == '?';
            if (optional) name.pop_back();
            auto& f = r.addInput(name, "probe input").flags(optional ? uint32_t(graph::Field::Optional) : 0u);
            if (mBuffer) f.buffer(16);
            else f.texture2D().format(mFormat);
        }
        for (const auto& name : mOutputs) {
            auto& f = r.addOutput(name, "probe output");
            if (mBuffer) f.buffer(16);
            else f.texture2D().format(mFormat);
        }
        return r;
    }
    void execute(graph::RenderContext&, const graph::RenderData&) override { probeLog().push_back(name()); }
    Properties properties() const override { return mProps; }
    bool hasSideEffects() const override { return mSideEffects; }

private:
    Properties mProps;
    std::vector<std::string> mInputs, mOutputs;
    gpu::Format mFormat = gpu::Format::RGBA32Float;
    bool mBuffer = false, mSideEffects = false;
};

class HistoryProbe : public graph::RenderPass {
public:
    HistoryProbe(gpu::DevicePtr device, const Properties&) : RenderPass(std::move(device)) {
        mKernel = testKernel(mDevice, "HistoryProbe.comp");
    }
    std::string type() const override { return "HistoryProbe"; }
    graph::RenderPassReflection reflect(const graph::CompileData&) const override {
        graph::RenderPassReflection r;
        r.addInternal("count", "frames seen").texture2D().format(gpu::Format::R32Float).flags(graph::Field::History);
        r.addOutput("output", "copy of count").texture2D().format(gpu::Format::R32Float);
        return r;
    }
    void execute(graph::RenderContext& ctx, const graph::RenderData& data) override {
        gpu::ShaderVars v(mKernel);
        v["gPrevious"] = data.historyTexture("count");
        v["gCurrent"] = data.texture("count");
        v["gOutput"] = data.texture("output");
        v["pc"]["historyValid"] = data.historyValid() ? 1u : 0u;
        dispatchOverOutput(ctx, data, v);
    }

private:
    gpu::ComputePipelinePtr mKernel;
};

// The two ends of a feedback loop through a history edge: HistoryRead forwards what its input "prev" (fed by a
// history edge) held, Ema blends it with a constant.
class HistoryRead : public graph::RenderPass {
public:
    HistoryRead(gpu::DevicePtr device, const Properties&) : RenderPass(std::move(device)) {
        mKernel = testKernel(mDevice, "HistoryRead.comp");
    }
    std::string type() const override { return "HistoryRead"; }
    graph::RenderPassReflection reflect(const graph::CompileData&) const override {
        graph::RenderPassReflection r;
        r.addInput("prev", "last frame's value").texture2D().format(gpu::Format::RGBA32Float);
        r.addOutput("out", "(valid ? prev : 0, valid, prev, 0)").texture2D().format(gpu::Format::RGBA32Float);
        return r;
    }
    void execute(graph::RenderContext& ctx, const graph::RenderData& data) override {
        gpu::ShaderVars v(mKernel);
        v["gPrev"] = data.texture("prev");
        v["gOut"] = data.texture("out");
        v["pc"]["historyValid"] = data.historyValid() ? 1u : 0u;
        dispatchOverOutput(ctx, data, v);
    }

private:
    gpu::ComputePipelinePtr mKernel;
};

class Ema : public graph::RenderPass {
public:
    Ema(gpu::DevicePtr device, const Properties& props) : RenderPass(std::move(device)) {
        mProperties.add("alpha", mAlpha, "weight of x").range(0, 1);
        mProperties.add("x", mX, "the value averaged");
        mProperties.read(props);
        mKernel = testKernel(mDevice, "Ema.comp");
    }
    std::string type() const override { return "Ema"; }
    graph::RenderPassReflection reflect(const graph::CompileData&) const override {
        graph::RenderPassReflection r;
        r.addInput("in", "the previous average").texture2D().format(gpu::Format::RGBA32Float);
        r.addOutput("ema", "(1 - alpha) * in + alpha * x").texture2D().format(gpu::Format::RGBA32Float);
        return r;
    }
    void execute(graph::RenderContext& ctx, const graph::RenderData& data) override {
        gpu::ShaderVars v(mKernel);
        v["gPrevious"] = data.texture("in");
        v["gEma"] = data.texture("ema");
        v["pc"]["alpha"] = mAlpha;
        v["pc"]["x"] = mX;
        dispatchOverOutput(ctx, data, v);
    }

private:
    float mAlpha = 0.25f, mX = 1.f;
    gpu::ComputePipelinePtr mKernel;
};

// Runs the kernel file named by its "kernel" property (a path), which writes "output" (rgba32f).
class KernelProbe : public graph::RenderPass {
public:
    KernelProbe(gpu::DevicePtr device, const Properties& props) : RenderPass(std::move(device)) {
        mProperties.add("kernel", mKernelPath, "the kernel file");
        mProperties.read(props);
        mKernel = gpu::ComputePipeline::create(mDevice, {mKernelPath});
    }
    std::string type() const override { return "KernelProbe"; }
    graph::RenderPassReflection reflect(const graph::CompileData&) const override {
        graph::RenderPassReflection r;
        r.addOutput("output", "what the kernel writes").texture2D().format(gpu::Format::RGBA32Float);
        return r;
    }
    void execute(graph::RenderContext& ctx, const graph::RenderData& data) override {
        gpu::ShaderVars v(mKernel);
        v["gOutput"] = data.texture("output");
        ctx.cmd->dispatchThreads(v, data.outputWidth(), data.outputHeight());
    }

private:
    std::string mKernelPath;
    gpu::ComputePipelinePtr mKernel;
};

}  // namespace

std::vector<std::string>& probeLog() {
    static std::vector<std::string> log;
    return log;
}

void registerTestPasses(graph::PassRegistry& r) {
    r.add<Probe>("Probe", "test pass with fields from its properties");
    r.add<HistoryProbe>("HistoryProbe", "test pass counting frames through a history field");
    r.add<KernelProbe>("KernelProbe", "test pass running the kernel file its properties name");
    r.add<HistoryRead>("HistoryRead", "test pass forwarding its history-edge input");
    r.add<Ema>("Ema", "test pass: exponential moving average of a constant");
}

}  // namespace ghost::test
