// bench-graph: the render graph's own CPU cost, measured side by side in one run:
// - compile time of a 10-pass graph (first compile builds the passes and their pipelines; a recompile after a
//   structural change reuses the pass instances),
// - CPU time per frame to execute (record) and submit the plan, for 10 passes that record nothing (framework
//   overhead alone) and for 10 one-dispatch passes (Blur with radius 0 at 8x8: binding, barriers, timestamps).
#include <chrono>
#include <cstdio>

#include "PassLibrary.h"
#include "core/Cli.h"
#include "core/Error.h"
#include "graph/GraphCompiler.h"
#include "graph/GraphRunner.h"

using namespace ghost;
using namespace ghost::graph;

namespace {

class Nop : public RenderPass {
public:
    Nop(gpu::DevicePtr d, const Properties&) : RenderPass(std::move(d)) {}
    std::string type() const override { return "Nop"; }
    RenderPassReflection reflect(const CompileData&) const override {
        RenderPassReflection r;
        r.addInput("input", "").texture2D().flags(Field::Optional);
        r.addOutput("output", "").texture2D();
        return r;
    }
    void execute(RenderContext&, const RenderData&) override {}
    Properties properties() const override { return {}; }
};

RenderGraph chain(const std::string& type, int n) {
    RenderGraph g(type + "_chain");
    Properties p;
    if (type == "Blur") p.set("radius", 0);
    if (type == "Blur") g.addPass("Src", "TestPattern");
    for (int i = 0; i < n; ++i) {
        std::string name = "P" + std::to_string(i);
        g.addPass(name, type, p);
        if (i > 0) g.addEdge("P" + std::to_string(i - 1) + ".output", name + ".input");
        else if (type == "Blur") g.addEdge("Src.output", name + ".input");
    }
    g.markOutput("P" + std::to_string(n - 1) + ".output");
    return g;
}

double ms(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

void measure(gpu::DevicePtr device, const std::string& type, int frames) {
    RenderGraph g = chain(type, 10);
    CompileOptions o;
    o.width = o.height = 8;
    auto t0 = std::chrono::steady_clock::now();
    auto plan = compileGraph(g, device, o);
    auto t1 = std::chrono::steady_clock::now();
    g.touch();
    plan = compileGraph(g, device, o);
    auto t2 = std::chrono::steady_clock::now();

    Profiler profiler;
    GraphRunner runner(device, g, &profiler);
    runner.setResolution(8, 8);
    runner.compile();
    for (int i = 0; i < 20; ++i) runner.renderFrame();  // warm up
    runner.finish();
    double record = 0, submit = 0, wait = 0, collect = 0;
    auto t3 = std::chrono::steady_clock::now();
    for (int i = 0; i < frames; ++i) {
        runner.renderFrame();
        record += runner.lastFrameCpuTimes().recordMs;
        submit += runner.lastFrameCpuTimes().submitMs;
        wait += runner.lastFrameCpuTimes().waitMs;
        collect += runner.lastFrameCpuTimes().collectMs;
    }
    auto t4 = std::chrono::steady_clock::now();
    runner.finish();
    std::printf("%-5s x10 | compile %7.2f ms | recompile %6.3f ms | per frame: record %6.1f us, submit %6.1f us, "
                "wait for GPU %6.1f us, collect timings %6.1f us, whole frame %7.1f us (%d frames)\n",
                type.c_str(), ms(t0, t1), ms(t1, t2), record * 1e3 / frames, submit * 1e3 / frames, wait * 1e3 / frames, collect * 1e3 / frames,
                ms(t3, t4) * 1e3 / frames, frames);
}

}  // namespace

int main(int argc, char** argv) {
    try {
        int frames = 500;
        std::string deviceName;
        Cli cli("bench-graph", "CPU cost of the render graph: compile time, and per-frame cost of a 10-pass plan.");
        cli.option("--frames", frames, "N", "frames to time (default 500)").option("--device", deviceName, "NAME", "device");
        if (!cli.parse(argc, argv)) return 0;
        passes::registerBuiltinPasses();
        PassRegistry::global().add<Nop>("Nop", "does nothing");
        gpu::DeviceDesc desc;
        desc.nameFilter = deviceName;
        desc.quiet = true;
        auto device = gpu::Device::create(desc);
        std::printf("device: %s\n", device->info().summary().c_str());
        measure(device, "Nop", frames);
        measure(device, "Blur", frames);
        return 0;
    } catch (const Error& e) {
        std::fprintf(stderr, "bench-graph: %s\n", e.what());
        return 1;
    }
}
