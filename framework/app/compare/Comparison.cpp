#include "Comparison.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "SceneAssets.h"
#include "app/common/RenderSetup.h"
#include "core/Error.h"
#include "core/File.h"
#include "graph/GraphFile.h"

namespace ghost::compare {

namespace fs = std::filesystem;

namespace {

const char* kPerFrameOption = "ghost-compare: the per-frame estimate is measured (Accumulate.mode=off)";

std::vector<std::string> samplerPasses(graph::RenderGraph& g) {
    std::vector<std::string> names;
    for (const auto& node : g.passes())
        if (g.currentProperties(node).has("spp")) names.push_back(node.name);
    return names;
}

// What a reader of the numbers must know about a method on a scene: that a ReSTIR method renders fewer bounces than
// the reference (its maxBounces set below the reference's), so its error includes the missing light.
// `sceneBounces`: the scene's render.maxBounces (what an unset maxBounces means); `bounces`: the reference's limit
// (a --reference-set maxBounces, else the scene's).
std::vector<std::string> methodNotes(graph::RenderGraph& g, uint32_t sceneBounces, uint32_t bounces) {
    std::vector<std::string> notes;
    for (const auto& node : g.passes()) {
        if (node.type != "GhostReSTIR-Initial") continue;
        const Properties p = g.currentProperties(node);
        const uint32_t b = p.has("maxBounces") ? p.get<uint32_t>("maxBounces", sceneBounces) : sceneBounces;
        if (b < bounces)
            notes.push_back("renders up to " + std::to_string(b) + " bounces (" + node.name +
                            ".maxBounces); the reference renders up to " + std::to_string(bounces) +
                            ", so its error includes the light of the longer paths");
    }
    return notes;
}

std::string frameName(uint32_t f) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "frame_%03u.exr", f);
    return buf;
}

}  // namespace

Comparison::Comparison(CompareOptions options, std::vector<MethodSpec> methods, std::vector<PropertyOverride> overrides)
    : mOptions(std::move(options)), mMethods(expandEqualTime(std::move(methods), mOptions.equalTimeMode())),
      mOverrides(std::move(overrides)) {}

std::vector<MethodSpec> Comparison::expandEqualTime(std::vector<MethodSpec> methods, bool equalTime) {
    std::vector<std::string> others;
    for (const auto& m : methods)
        if (!isNullScattering(m)) others.push_back(m.name);
    if (!equalTime || others.size() < 2) return methods;
    std::vector<MethodSpec> out;
    for (const auto& m : methods) {
        if (!isNullScattering(m) || !m.matchTo.empty()) {
            out.push_back(m);
            continue;
        }
        for (const auto& other : others) {
            MethodSpec e = m;
            e.name = m.name + "@" + other;
            e.matchTo = other;
            out.push_back(e);
        }
    }
    return out;
}

Comparison::~Comparison() = default;

graph::RenderGraph Comparison::methodGraph(const MethodSpec& m, uint32_t spp) const {
    graph::RenderGraph g = graph::loadGraph(m.file);
    for (const auto& node : g.passes())
        if (node.type == "Accumulate") g.overrideProperty({node.name, "mode", "off", kPerFrameOption});
    if (spp) app::applySpp(g, spp);
    for (const auto& ov : mOverrides)
        if (g.findPass(ov.pass)) g.overrideProperty(ov);  // the specific one wins over --spp and the above
    return g;
}

void Comparison::prepare() {
    // Every --set must reach a pass of some method graph.
    for (const auto& ov : mOverrides) {
        bool found = false;
        std::string passes;
        for (const auto& m : mMethods) {
            graph::RenderGraph g = graph::loadGraph(m.file);
            found |= g.findPass(ov.pass) != nullptr;
            passes += (passes.empty() ? "" : "; ") + m.name + ": " + g.passNames();
        }
        if (!found) fail(ov.option, ": no method graph has a pass '", ov.pass, "' (", passes, ")");
    }
    gpu::DeviceDesc desc;
    desc.nameFilter = mOptions.deviceName;
    mDevice = gpu::Device::create(desc);
    std::fprintf(stderr, "ghost-compare: device %s\n", mDevice->info().name.c_str());
    const fs::path referenceGraph = fs::path(GHOST_SOURCE_DIR) / "graphs/reference.json";
    if (mOptions.reference != "auto")
        loadReferenceFile(mOptions.reference, mOptions.res);
    else
        app::loadConfiguredGraph(referenceGraph, 0, mOptions.referenceOverrides);  // a --reference-set to no pass fails
    // A method rendering other bounces than the reference measures missing light, not noise: say so.
    bool methodBounces = false, referenceBounces = false;
    for (const auto& ov : mOverrides) methodBounces |= ov.property == "maxBounces";
    for (const auto& ov : mOptions.referenceOverrides) referenceBounces |= ov.property == "maxBounces";
    if (methodBounces && !referenceBounces && mOptions.reference == "auto")
        std::fprintf(stderr,
                     "ghost-compare: warning: --set changes maxBounces of a method but the reference renders the "
                     "scene's (add --reference-set PathTracer.maxBounces=N to match)\n");
    // Compiling every graph on every scene builds the passes: a property a pass refuses fails here.
    for (const auto& file : mOptions.scenes) {
        auto scene = app::loadSceneOnDevice(mDevice, file, &mOptions.res);
        for (const auto& m : mMethods) {
            graph::RenderGraph g = methodGraph(m, isNullScattering(m) ? 1 : 0);
            graph::GraphRunner runner(mDevice, g);
            runner.setResolution(mOptions.res.width, mOptions.res.height);
            runner.setScene(scene.get());
            measuredOutput(runner.compile(), g);
        }
        if (mOptions.reference == "auto" && !mOptions.referenceOverrides.empty()) {
            graph::RenderGraph g = app::loadConfiguredGraph(referenceGraph, 0, mOptions.referenceOverrides);
            graph::GraphRunner runner(mDevice, g);  // a --reference-set value the pass refuses fails here
            runner.setResolution(mOptions.res.width, mOptions.res.height);
            runner.setScene(scene.get());
            runner.compile();
        }
    }
    mEvaluator = std::make_unique<Evaluator>(mDevice, mOptions.res, mOptions.exposure);
}

EqualTimeChoice Comparison::chooseEqualTimeSpp(SceneResult& sr, Scene& scene, const MethodSpec& m) {
    EqualTimeChoice choice;
    for (const auto& other : sr.methods)
        if (!isNullScattering(other.name) && (m.matchTo.empty() || other.name == m.matchTo)) {
            choice.matched = other.name;
            choice.targetMs = other.medianGpuMs;
            break;
        }
    if (choice.matched.empty()) {
        std::fprintf(stderr, "  %s/%s: no other method to match in time: 1 path per pixel\n", sr.name.c_str(),
                     m.name.c_str());
        choice.spp = 1;
        return choice;
    }
    Calibration c1 = calibrateAt(sr, scene, m, 1, choice);
    uint32_t n = sppForTime(choice.targetMs, c1.overheadMs, c1.samplerMs);
    if (n > 1) {
        Calibration cn = calibrateAt(sr, scene, m, n, choice);
        n = sppForTime(choice.targetMs, c1.overheadMs, cn.samplerMs / double(cn.spp));
    }
    std::fprintf(stderr, "  %s/%s: equal time with %s (%.2f ms GPU per frame): %u paths per pixel\n", sr.name.c_str(),
                 m.name.c_str(), choice.matched.c_str(), choice.targetMs, n);
    choice.spp = n;
    return choice;
}

Calibration Comparison::calibrateAt(SceneResult& sr, Scene& scene, const MethodSpec& m, uint32_t spp,
                                     EqualTimeChoice& choice) {
    graph::RenderGraph g = methodGraph(m, spp);
    GraphRunRequest req;
    // The run's own first frame times (up to kCalibrationFrames, at least 4 frames, the last time repeated): a
    // playing sequence costs more per path than its first frame held still (each frame's medium is new to the
    // caches, and its frames differ), so a calibration at one time would give the path tracer more than the other
    // method's time (the explosion: 22 paths measured at 1.48x Ghost ReSTIR's frame, build/lk/time32k).
    constexpr size_t kCalibrationFrames = 8;
    req.times.assign(sr.times.begin(), sr.times.begin() + std::min(sr.times.size(), kCalibrationFrames));
    while (req.times.size() < 4) req.times.push_back(req.times.back());
    req.seed = mOptions.seed + 7919;  // calibration images are thrown away
    req.readEveryFrame = false;
    req.label = sr.name + "/" + m.name + " calibration at " + std::to_string(spp) + " spp";
    auto run = runGraph(mDevice, scene, g, mOptions.res, req);
    choice.calibrations.push_back(calibrationOf(run.timings, samplerPasses(g), spp));
    choice.calibrations.back().times = req.times;
    return choice.calibrations.back();
}

MethodResult Comparison::checkEqualTime(SceneResult& sr, Scene& scene, const MethodSpec& m, EqualTimeChoice& choice,
                                        MethodResult measured) {
    constexpr double kEqualTimeTolerance = 0.1;
    const double ratio = measured.medianGpuMs / choice.targetMs;
    std::fprintf(stderr, "  %s/%s: measured %.2f ms GPU per frame at %u paths per pixel, %.2fx the target %.2f ms\n",
                 sr.name.c_str(), m.name.c_str(), measured.medianGpuMs, measured.spp, ratio, choice.targetMs);
    if (!(std::abs(ratio - 1.0) > kEqualTimeTolerance)) return measured;
    // The run itself is the calibration at n paths.
    graph::RenderGraph g = methodGraph(m, measured.spp);
    const std::vector<std::string> samplers = samplerPasses(g);
    Calibration c;
    c.spp = measured.spp;
    c.times = sr.times;
    for (const auto& [pass, ms] : measured.passMedianMs)
        (std::find(samplers.begin(), samplers.end(), pass) != samplers.end() ? c.samplerMs : c.overheadMs) += ms;
    choice.calibrations.push_back(c);
    // A busy machine only adds time, and one run's median can carry a burst of it (3 frames): measure that spp once
    // more and keep the cheaper of the two per-path costs, so that one slow run does not move the choice.
    const Calibration remeasured = calibrateAt(sr, scene, m, measured.spp, choice);
    const double perPath = std::min(c.samplerMs, remeasured.samplerMs) / double(c.spp);
    const uint32_t n = sppForTime(choice.targetMs, std::min(c.overheadMs, remeasured.overheadMs), perPath);
    std::fprintf(stderr, "  %s/%s: off by more than %.0f%%: calibrated again from that run and one more: %u paths per pixel\n",
                 sr.name.c_str(), m.name.c_str(), kEqualTimeTolerance * 100, n);
    if (n == measured.spp) return measured;
    choice.spp = n;
    MethodResult again = renderMethod(sr, scene, m, n);
    std::fprintf(stderr, "  %s/%s: measured %.2f ms GPU per frame at %u paths per pixel, %.2fx the target\n",
                 sr.name.c_str(), m.name.c_str(), again.medianGpuMs, n, again.medianGpuMs / choice.targetMs);
    return again;
}

MethodResult Comparison::renderMethod(SceneResult& sr, Scene& scene, const MethodSpec& m, uint32_t spp) {
    MethodResult mr;
    mr.name = m.name;
    mr.graphFile = m.file.string();
    mr.spp = spp;
    graph::RenderGraph g = methodGraph(m, spp);
    uint32_t referenceBounces = scene.desc().render.maxBounces;
    for (const auto& ov : mOptions.referenceOverrides)
        if (ov.property == "maxBounces" && ov.value.is_number_unsigned()) referenceBounces = ov.value.get<uint32_t>();
    mr.notes = methodNotes(g, scene.desc().render.maxBounces, referenceBounces);
    for (const std::string& note : mr.notes) std::fprintf(stderr, "  %s/%s: note: %s\n", sr.name.c_str(), m.name.c_str(), note.c_str());
    GraphRunRequest req;
    req.times = sr.times;
    req.seed = mOptions.seed;
    req.label = sr.name + "/" + m.name;
    auto run = runGraph(mDevice, scene, g, mOptions.res, req);
    mr.metrics = run.metrics;
    // Paths a limit cut short bias the image: the report says so beside the method (runGraph printed them).
    for (const std::string& w : run.warnings) mr.notes.push_back("warning: " + w);
    const fs::path dir = fs::path(sr.name) / "methods" / m.name;
    ensureDirectory(fs::path(mOptions.outDir) / dir);
    for (uint32_t f = 0; f < run.images.size(); ++f) {
        FrameResult fr;
        fr.frame = f;
        fr.time = sr.times[f];
        fr.reference = sr.references.size() == 1 ? 0 : f;
        fr.timing = run.timings[f];
        Evaluation e = mEvaluator->evaluate(run.images[f], sr.references[fr.reference].image);
        fr.mape = e.mape;
        fr.relMse = e.relMse;
        mr.exrs.push_back(dir / frameName(f));
        writeExr(fs::path(mOptions.outDir) / mr.exrs.back(), run.images[f]);
        mr.meanMape += e.mape / double(run.images.size());
        mr.meanRelMse += e.relMse / double(run.images.size());
        mr.frames.push_back(fr);
        if (f + 1 == run.images.size()) mr.last = std::move(e);
    }
    mr.medianGpuMs = medianGpuMs(run.timings);
    std::vector<double> wall;
    for (const auto& t : run.timings) wall.push_back(t.wallMs);
    mr.medianWallMs = computeStats(wall).median;
    for (const auto& [pass, ms] : run.timings.front().passMs) mr.passMedianMs[pass] = medianPassMs(run.timings, pass);
    std::fprintf(stderr, "  %s/%s: MAPE %.4f, relMSE %.4f, %.2f ms GPU per frame\n", sr.name.c_str(), m.name.c_str(),
                 mr.meanMape, mr.meanRelMse, mr.medianGpuMs);
    return mr;
}

std::vector<SceneResult> Comparison::run() {
    std::vector<SceneResult> results;
    ReferenceCache cache(mOptions.cacheDir);
    ReferenceSettings rs;
    rs.graphFile = fs::path(GHOST_SOURCE_DIR) / "graphs/reference.json";
    rs.spp = mOptions.referenceSpp;
    rs.seed = mOptions.seed + 1000003;  // independent of the methods' streams
    rs.res = mOptions.res;
    rs.overrides = mOptions.referenceOverrides;
    for (size_t si = 0; si < mOptions.scenes.size(); ++si) {
        const std::string& file = mOptions.scenes[si];
        SceneResult sr;
        sr.name = fs::path(file).stem().string();
        sr.file = file;
        std::fprintf(stderr, "ghost-compare: scene %zu/%zu '%s'\n", si + 1, mOptions.scenes.size(), file.c_str());
        auto scene = app::loadSceneOnDevice(mDevice, file, &mOptions.res);
        for (uint32_t f = 0; f < mOptions.frames; ++f)
            sr.times.push_back(mOptions.timeGiven ? double(mOptions.time) : double(f) / double(mOptions.fps));

        // References: one per frame time; a static scene (or --time) looks the same at every frame.
        const bool oneTime = mOptions.timeGiven || !sceneIsAnimated(scene->desc());
        const fs::path refDir = fs::path(sr.name) / "reference";
        ensureDirectory(fs::path(mOptions.outDir) / refDir);
        if (mOptions.reference != "auto") {
            sr.references.push_back(loadReferenceFile(mOptions.reference, mOptions.res));
        } else {
            const std::string sceneHash = hashSceneContent(scene->desc());
            for (size_t f = 0; f < (oneTime ? 1 : sr.times.size()); ++f)
                sr.references.push_back(cache.get(mDevice, *scene, rs, sceneHash, sr.times[f], sr.name));
        }
        for (size_t r = 0; r < sr.references.size(); ++r) {
            sr.referenceExrs.push_back(refDir / frameName(uint32_t(r)));
            writeExr(fs::path(mOptions.outDir) / sr.referenceExrs.back(), sr.references[r].image);
        }
        sr.referenceDisplay = mEvaluator->display(sr.references.back().image);

        // The fixed-cost methods first: Null-Scattering's equal-time paths per pixel match one of them.
        std::vector<MethodResult> byIndex(mMethods.size());
        for (int pass = 0; pass < 2; ++pass)
            for (size_t i = 0; i < mMethods.size(); ++i) {
                const MethodSpec& m = mMethods[i];
                if (isNullScattering(m) != (pass == 1)) continue;
                std::fprintf(stderr, "ghost-compare: %s: method %s\n", sr.name.c_str(), m.name.c_str());
                uint32_t spp = 0;
                EqualTimeChoice choice;
                if (isNullScattering(m)) {
                    if (mOptions.equalTimeMode()) choice = chooseEqualTimeSpp(sr, *scene, m);
                    spp = choice.spp;  // 1 at equal frames (EqualTimeChoice's default)
                }
                byIndex[i] = renderMethod(sr, *scene, m, spp);
                if (!choice.matched.empty()) byIndex[i] = checkEqualTime(sr, *scene, m, choice, std::move(byIndex[i]));
                byIndex[i].equalTime = choice;
                if (!choice.matched.empty() && sr.equalTime.matched.empty()) sr.equalTime = choice;
                sr.methods.push_back(byIndex[i]);
            }
        sr.methods = std::move(byIndex);
        results.push_back(std::move(sr));
    }
    return results;
}

}  // namespace ghost::compare
