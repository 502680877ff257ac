// Comparison: one ghost-compare run. prepare() loads and compiles every method graph on every scene with the
// run's overrides, so a bad graph, scene or property fails before anything renders; run() then renders, per
// scene: the references of the frame times, every method over the same frames (Accumulate passes off: the
// per-frame estimate is measured, as the paper's per-frame MAPE of the real-time output), Null-Scattering at
// equal time or at one path per pixel, and measures each frame against the reference of its time.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "CompareOptions.h"
#include "EqualTime.h"
#include "Evaluator.h"
#include "GraphRun.h"
#include "Reference.h"

namespace ghost::compare {

struct FrameResult {
    uint32_t frame = 0;
    double time = 0;
    double mape = 0, relMse = 0;
    size_t reference = 0;  // index into SceneResult::references
    FrameTiming timing;
};

struct MethodResult {
    std::string name, graphFile;
    uint32_t spp = 0;  // paths per pixel per frame of a Null-Scattering method (0: not a path count)
    std::vector<FrameResult> frames;
    double medianGpuMs = 0, medianWallMs = 0, meanMape = 0, meanRelMse = 0;
    std::map<std::string, double> passMedianMs;
    std::map<std::string, double> metrics;    // the passes' own metrics after the last frame
    std::vector<std::string> notes;           // what a reader must know (e.g. fewer bounces than the reference)
    Evaluation last;                          // the last frame's measurement and images
    std::vector<std::filesystem::path> exrs;  // per frame, relative to the output folder
    EqualTimeChoice equalTime;                // a Null-Scattering entry at equal time: what it matched
};

struct SceneResult {
    std::string name, file;
    std::vector<double> times;                         // per frame
    std::vector<Reference> references;                 // per distinct time (one for a static scene)
    std::vector<std::filesystem::path> referenceExrs;  // relative to the output folder
    Image referenceDisplay;                            // the last frame's reference, tone-mapped
    std::vector<MethodResult> methods;
    EqualTimeChoice equalTime;  // the first Null-Scattering entry's (each entry keeps its own in MethodResult)
};

class Comparison {
public:
    Comparison(CompareOptions options, std::vector<MethodSpec> methods, std::vector<PropertyOverride> overrides);
    ~Comparison();
    void prepare();
    std::vector<SceneResult> run();
    const CompareOptions& options() const { return mOptions; }
    const gpu::Device& device() const { return *mDevice; }
    static bool isNullScattering(const std::string& name) {
        return name == "null_scattering" || name.rfind("null_scattering@", 0) == 0;
    }
    static bool isNullScattering(const MethodSpec& m) { return isNullScattering(m.name); }
    // Equal time with two or more other methods: null_scattering becomes one entry per method it matches
    // ("null_scattering@ghost_restir", "null_scattering@baseline"), each at the paths per pixel of that method's
    // time. Otherwise the list is unchanged.
    static std::vector<MethodSpec> expandEqualTime(std::vector<MethodSpec> methods, bool equalTime);

private:
    graph::RenderGraph methodGraph(const MethodSpec& m, uint32_t spp) const;
    MethodResult renderMethod(SceneResult& scene, Scene& loaded, const MethodSpec& m, uint32_t spp);
    EqualTimeChoice chooseEqualTimeSpp(SceneResult& scene, Scene& loaded, const MethodSpec& m);
    // A calibration run of `m` at `spp` paths per pixel (4 frames, images thrown away), added to choice.calibrations.
    Calibration calibrateAt(SceneResult& scene, Scene& loaded, const MethodSpec& m, uint32_t spp,
                            EqualTimeChoice& choice);
    // Prints the measured time's ratio to the target; when it is off by more than kEqualTimeTolerance (a
    // calibration under load can miss by 30%), calibrates again from the run itself and renders once more.
    MethodResult checkEqualTime(SceneResult& scene, Scene& loaded, const MethodSpec& m, EqualTimeChoice& choice,
                                MethodResult measured);

    CompareOptions mOptions;
    std::vector<MethodSpec> mMethods;
    std::vector<PropertyOverride> mOverrides;
    gpu::DevicePtr mDevice;
    std::unique_ptr<Evaluator> mEvaluator;
};

}  // namespace ghost::compare
