// GhostReSTIRTest: Ghost ReSTIR (passes/GhostReSTIR) is right (docs/algorithms.md section 6):
// - unbiased: the image mean of Initial alone, of spatial-only reuse, and of temporal + spatial reuse on a static
//   scene, equals the Null-Scattering PathTracer's mean on a heterogeneous anisotropic medium under a quad light and under a sky,
//   per 4x4 block too; and under camera motion with a medium that changes every frame, against the PathTracer at
//   each frame's time;
// - a partition of unity: the resampling MIS weights (shaders/restir/ResamplingMis.glsl) of all techniques sum to
//   one for every sample some technique can produce (random confidences and targets, zeros included);
// - consistent: the target stored by every stage equals the target replayed at shading (Shade's verifyTarget), on
//   every shipped scene, with no non-finite estimate and no path or replay cut short.
// Statistics: spatial-only frames are independent, so the per-frame image means give the standard error; with
// temporal reuse frames are correlated, so independent runs (different seeds) give it. Each check is |difference|
// < 4 combined standard errors (about 99.99% two-sided for normal means) plus 1e-3 absolute. Seeds are fixed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>

#include "GpuTestEnv.h"
#include "PassLibrary.h"
#include "PathTracerScenes.h"
#include "scene/Math.h"
#include "scene/SceneGpu.h"

using namespace ghost;
using namespace ghost::test;
namespace fs = std::filesystem;

namespace {

constexpr uint32_t kRes = 16;

fs::path restirBlob() {
    static fs::path p = writeVdb("restir_blob.vdb", {"density"}, 16, [](const std::string&, int i, int j, int k) {
        return 0.5f + 0.45f * std::sin(0.7f * float(i)) * std::cos(0.5f * float(j)) * std::sin(0.9f * float(k) + 0.3f);
    });
    return p;
}

std::string restirScene(const std::string& lighting, float densityScale = 4.0f, uint32_t maxBounces = 3) {
    return "{\"camera\": {\"position\": [0.0, 0.3, 2.6], \"target\": [0.0, 0.0, 0.0], \"fovY\": 28},\n"
           "\"volumes\": [{\"name\": \"blob\", \"file\": \"" + restirBlob().string() +
           "\", \"transform\": {\"scale\": 0.0625, \"translate\": [-0.46875, -0.46875, -0.46875]}, \"densityScale\": " +
           std::to_string(densityScale) + ", \"albedo\": [0.9, 0.7, 0.5], \"anisotropy\": 0.6}],\n" + lighting +
           ",\n\"render\": {\"resolution\": [16, 16], \"maxBounces\": " + std::to_string(maxBounces) + "}\n}\n";
}

const char* kQuadLight =
    R"("lights": [{"type": "quad", "position": [0.0, 0.75, 0.0], "u": [0.5, 0.0, 0.0], "v": [0.0, 0.0, 0.5], "radiance": [12, 12, 12]}])";

// A medium that moves and changes: 6 frames of a 24 fps sequence, a blob (the restir_blob pattern inside a
// sphere of radius 5.5 voxels) whose centre moves one voxel along x per frame, so voxels fill and empty; the camera
// moves too (about one pixel per frame at 16x16). Frame f is shown at time (f + 0.5) / 24.
constexpr uint32_t kAnimatedFrames = 6;
double animatedTime(uint32_t f) { return (double(f) + 0.5) / 24.0; }
// The start of an animated scene file: its camera (moving: about one pixel per frame at 16x16) and the opening of
// its volume, a kAnimatedFrames-frame 24 fps sequence of the files `pattern` in the restir_blob's box.
std::string animatedSceneStart(bool cameraMoves, const std::string& volume, const std::string& pattern) {
    const std::string end = cameraMoves ? "[0.5, 0.45, 2.5], \"target\": [0.05, 0.0, 0.0]"
                                        : "[0.0, 0.3, 2.6], \"target\": [0.0, 0.0, 0.0]";
    return "{\"camera\": {\"position\": [0.0, 0.3, 2.6], \"target\": [0.0, 0.0, 0.0], \"fovY\": 28,\n"
           "  \"keyframes\": [{\"time\": 0.0, \"position\": [0.0, 0.3, 2.6], \"target\": [0.0, 0.0, 0.0]},\n"
           "                {\"time\": 0.25, \"position\": " + end + "}]},\n"
           "\"volumes\": [{\"name\": \"" + volume + "\", \"file\": \"" + pattern +
           "\", \"firstFrame\": 0, \"lastFrame\": " + std::to_string(kAnimatedFrames - 1) +
           ", \"fps\": 24, \"loop\": false,"
           " \"transform\": {\"scale\": 0.0625, \"translate\": [-0.46875, -0.46875, -0.46875]},";
}

std::string animatedScene(bool cameraMoves = true, bool mediumMoves = true) {
    for (uint32_t f = 0; f < kAnimatedFrames; ++f) {
        char name[64];
        std::snprintf(name, sizeof(name), "restir_anim%d_%04u.vdb", int(mediumMoves), f);
        const uint32_t shift = mediumMoves ? f : 0u;
        writeVdb(name, {"density"}, 16, [shift](const std::string&, int i, int j, int k) {
            const float dx = float(i) - 5.0f - float(shift), dy = float(j) - 7.5f, dz = float(k) - 7.5f;
            if (dx * dx + dy * dy + dz * dz > 5.5f * 5.5f) return 0.0f;
            return 0.5f + 0.45f * std::sin(0.7f * float(i) + 0.4f * float(shift)) * std::cos(0.5f * float(j)) *
                              std::sin(0.9f * float(k) + 0.3f);
        });
    }
    const std::string pattern = (testFolder() / ("restir_anim" + std::to_string(int(mediumMoves)) + "_####.vdb")).string();
    return animatedSceneStart(cameraMoves, "blob", pattern) + " \"densityScale\": 4.0, \"albedo\": [0.9, 0.7, 0.5], \"anisotropy\": 0.6}],\n" + std::string(kQuadLight) +
           ",\n\"render\": {\"resolution\": [16, 16], \"maxBounces\": 3}\n}\n";
}

// An emitting medium that changes every frame, under the camera motion of animatedScene and a dim sky: the same
// moving sphere of blob, with a temperature grid (the blackbody: the colour varies from voxel to voxel, as in the
// EmberGen fire) and a low albedo, so most of the image is the medium's emission along the camera rays.
std::string emittingScene() {
    for (uint32_t f = 0; f < kAnimatedFrames; ++f) {
        char name[64];
        std::snprintf(name, sizeof(name), "restir_fire_%04u.vdb", f);
        writeVdb(name, {"density", "temperature"}, 16, [f](const std::string& grid, int i, int j, int k) {
            const float dx = float(i) - 5.0f - float(f), dy = float(j) - 7.5f, dz = float(k) - 7.5f;
            if (dx * dx + dy * dy + dz * dz > 5.5f * 5.5f) return 0.0f;
            if (grid == "temperature")
                return 0.55f + 0.45f * std::sin(0.9f * float(i) + 0.7f * float(k) + 0.6f * float(f)) *
                                   std::cos(0.6f * float(j));
            return 0.5f + 0.45f * std::sin(0.7f * float(i) + 0.4f * float(f)) * std::cos(0.5f * float(j)) *
                              std::sin(0.9f * float(k) + 0.3f);
        });
    }
    return animatedSceneStart(true, "fire", (testFolder() / "restir_fire_####.vdb").string()) +
           " \"densityGrid\": \"density\", \"temperatureGrid\": \"temperature\", \"temperatureScale\": 1500.0,"
           " \"temperatureOffset\": 500.0, \"densityScale\": 4.0, \"albedo\": [0.3, 0.3, 0.3], \"anisotropy\": 0.0}],\n"
           "\"environment\": {\"color\": [0.05, 0.05, 0.06]},\n"
           "\"render\": {\"resolution\": [16, 16], \"maxBounces\": 3}\n}\n";
}

// The Ghost ReSTIR graph of graphs/ghost_restir.json without accumulation (output: Shade.color). cameraShift ""
// keeps the Initial pass's default; history "temporal" feeds the next frame's temporal reuse from the Temporal
// pass's own copy (as graphs/ghost_restir.json does), "spatial" from the Spatial pass's output. estimateEdge: Shade
// shows the Spatial pass's expected estimate (as graphs/ghost_restir.json), else F * W.
graph::RenderGraph ghostGraph(bool temporal, bool spatial, bool verify, const std::string& shift = "hybrid",
                              const std::string& previousVolume = "exact", const std::string& cameraShift = "",
                              const std::string& history = "temporal", bool estimateEdge = true) {
    passes::registerBuiltinPasses();
    graph::RenderGraph g("ghost_restir_test");
    g.addPass("GBuffer", "GBuffer", Properties());
    Properties ip;
    ip.set("shift", shift);
    if (!cameraShift.empty()) ip.set("cameraShift", cameraShift);
    g.addPass("Initial", "GhostReSTIR-Initial", ip);
    Properties sp;
    sp.set("neighbours", 3u);
    sp.set("radius", 5.0f);
    sp.set("enabled", spatial);
    g.addPass("Spatial", "GhostReSTIR-Spatial", sp);
    Properties sh;
    sh.set("verifyTarget", verify);
    g.addPass("Shade", "GhostReSTIR-Shade", sh);
    g.addEdge("GBuffer.posW", "Spatial.posW");
    if (temporal) {
        Properties tp;
        tp.set("previousVolume", previousVolume);
        g.addPass("Temporal", "GhostReSTIR-Temporal", tp);
        g.addEdge("GBuffer.motion", "Temporal.motion");
        g.addEdge("GBuffer.posW", "Temporal.posW");
        g.addEdge("Initial.reservoirs", "Temporal.reservoirs");
        g.addEdge("Temporal.reservoirs", "Spatial.reservoirs");
        g.addEdge(history == "spatial" ? "Spatial.reused" : "Temporal.history", "Temporal.prevReservoirs", true);
        // As graphs/ghost_restir.json: frames whose camera moved or medium changed read the Spatial pass's output.
        if (history == "temporal") g.addEdge("Spatial.reused", "Temporal.prevReservoirsMoving", true);
    } else {
        g.addEdge("Initial.reservoirs", "Spatial.reservoirs");
    }
    g.addEdge("Spatial.reused", "Shade.reservoirs");
    if (estimateEdge) g.addEdge("Spatial.estimate", "Shade.estimate");  // as graphs/ghost_restir.json
    g.markOutput("Shade.color");
    return g;
}

double imageMean(const Image& img) {
    double s = 0;
    for (uint32_t y = 0; y < img.height; ++y)
        for (uint32_t x = 0; x < img.width; ++x) {
            const float* p = img.pixel(x, y);
            s += (double(p[0]) + double(p[1]) + double(p[2])) / 3.0;
        }
    return s / double(img.width * img.height);
}

void expectSameMean(const SampleStats& a, const SampleStats& b, const std::string& what) {
    const double se = std::sqrt(a.stdError * a.stdError + b.stdError * b.stdError);
    EXPECT_LT(std::abs(a.mean - b.mean), 4.0 * se + 1e-3)
        << what << ": ReSTIR " << a.mean << " +- " << a.stdError << ", PathTracer " << b.mean << " +- " << b.stdError;
    std::printf("[ stats    ] %s: ReSTIR %.5f +- %.5f (n %zu), PathTracer %.5f +- %.5f (n %zu), z = %.2f\n", what.c_str(),
                a.mean, a.stdError, a.n, b.mean, b.stdError, b.n, (a.mean - b.mean) / se);
}

// Mean over one block of b x b pixels (channel average).
double blockMean(const Image& img, uint32_t bx, uint32_t by, uint32_t b) {
    double s = 0;
    for (uint32_t y = by * b; y < (by + 1) * b; ++y)
        for (uint32_t x = bx * b; x < (bx + 1) * b; ++x) {
            const float* p = img.pixel(x, y);
            s += (double(p[0]) + double(p[1]) + double(p[2])) / 3.0;
        }
    return s / double(b * b);
}

// Per-block statistics over independent frames (block size kBlock): errors that cancel in the image mean show here.
constexpr uint32_t kBlock = 4;
std::vector<SampleStats> blockStats(const std::vector<Image>& frames) {
    const uint32_t nx = frames[0].width / kBlock, ny = frames[0].height / kBlock;
    std::vector<SampleStats> out;
    for (uint32_t by = 0; by < ny; ++by)
        for (uint32_t bx = 0; bx < nx; ++bx) {
            std::vector<double> v;
            for (const Image& img : frames) v.push_back(blockMean(img, bx, by, kBlock));
            out.push_back(sampleStats(v));
        }
    return out;
}

// Every block agrees within 4.5 combined standard errors plus 1e-3 (16 blocks: a family-wise false alarm rate
// of about 1e-4 for normal means); prints the worst block.
void expectSameBlocks(const std::vector<SampleStats>& a, const std::vector<SampleStats>& b, const std::string& what) {
    double worstZ = 0;
    size_t worst = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        const double se = std::sqrt(a[i].stdError * a[i].stdError + b[i].stdError * b[i].stdError);
        EXPECT_LT(std::abs(a[i].mean - b[i].mean), 4.5 * se + 1e-3) << what << ", block " << i << ": ReSTIR " << a[i].mean
                                                                      << ", PathTracer " << b[i].mean << " +- " << se;
        const double z = se > 1e-6 ? (a[i].mean - b[i].mean) / se : 0.0;  // exact blocks (sky only): no z
        if (std::abs(z) > std::abs(worstZ)) worstZ = z, worst = i;
    }
    std::printf("[ stats    ] %s: %zu blocks of %ux%u, worst block %zu at z = %.2f\n", what.c_str(), a.size(), kBlock, kBlock,
                worst, worstZ);
}

struct PathTracerRun {
    SampleStats mean;
    std::vector<SampleStats> blocks;
};
PathTracerRun pathTracerRun(Scene& scene, uint32_t frames, double time = 0.0, std::vector<Image>* images = nullptr) {
    Properties p;
    p.set("spp", 8u);
    RenderResult pt = renderPathTracer(scene, p, frames, 91, time);
    if (images) *images = pt.frames;
    EXPECT_EQ(pt.truncatedPaths, 0.0);
    std::vector<double> means;
    for (const Image& img : pt.frames) means.push_back(imageMean(img));
    return {sampleStats(means), blockStats(pt.frames)};
}

// The two lightings of the unbiasedness tests, and the test scene under one of them at kRes x kRes.
struct Lighting {
    const char* name;
    const char* json;
};
const Lighting kLightings[] = {{"quad light", kQuadLight}, {"sky", R"("environment": {"color": [0.6, 0.7, 1.0]})"}};
std::unique_ptr<Scene> lightingScene(const std::string& prefix, const Lighting& l) {
    return loadGpuScene(writeScene(prefix + l.name[0] + ".json", restirScene(l.json)), kRes, kRes);
}

// Independent frames (no temporal reuse) against a PathTracer run: the mean of the frames' image means, and
// every block.
void expectUnbiasedFrames(const std::vector<Image>& frames, const PathTracerRun& reference, const std::string& what) {
    std::vector<double> means;
    for (const Image& img : frames) means.push_back(imageMean(img));
    expectSameMean(sampleStats(means), reference.mean, what);
    expectSameBlocks(blockStats(frames), reference.blocks, what + ", per block");
}

// MAPE of one frame against a reference, |x - r| / (r + 0.01) over pixels and channels (the ErrorMeasure pass's
// definition).
double mape(const Image& img, const Image& ref) {
    double s = 0;
    for (uint32_t y = 0; y < img.height; ++y)
        for (uint32_t x = 0; x < img.width; ++x)
            for (int c = 0; c < 3; ++c) {
                const double r = ref.pixel(x, y)[c];
                s += std::abs(double(img.pixel(x, y)[c]) - r) / (r + 0.01);
            }
    return s / double(3 * img.width * img.height);
}

// Every neighbour shift the pass tried is counted under exactly one outcome (shift.*; noNeighbour counts the
// neighbours that were no technique), and the successful ones under exactly one target-ratio bin.
void expectShiftOutcomesAddUp(std::map<std::string, double>& m, const std::string& pass) {
    double tried = 0, bins = 0;
    for (const char* o : {"success", "endedEarly", "otherEvent", "ruleChanged", "blocked", "notScatter", "badJacobian"})
        tried += m[pass + ".shift." + o];
    for (const char* kind : {"replay", "mapped"})
        for (const char* b : {"lt0.0625", "lt0.25", "lt1", "lt2", "lt4", "ge4"}) bins += m[pass + ".shiftRatio." + kind + "." + b];
    EXPECT_EQ(tried, m[pass + ".neighbourShifts"]) << pass;
    EXPECT_LE(bins, m[pass + ".shift.success"]) << pass;
    EXPECT_GT(bins, 0.9 * m[pass + ".shift.success"]) << pass;
}

// The average image of frames [first, end) of a render.
Image averageImage(const std::vector<Image>& frames, size_t first, size_t end) {
    Image avg = frames[first];
    for (size_t f = first + 1; f < end; ++f)
        for (size_t i = 0; i < avg.rgba.size(); ++i) avg.rgba[i] += frames[f].rgba[i];
    for (float& v : avg.rgba) v /= float(end - first);
    return avg;
}

// Spatial.colourVariance 0: the pixel's estimate gives the canonical the share the resampling gives it, so it is
// the estimate the output reservoirs keep, with the luminance of their F * W.
const PropertyOverride kResamplingShare{"Spatial", "colourVariance", 0.0, "test"};

// The PathTracer's reference of an animated scene's frames first .. kAnimatedFrames - 1 (48 frames of 8 paths
// each at animatedTime(f)): per frame, the average image per PathTracer frame index over those times (for the
// blocks), and the mean over those frames.
struct AnimatedReference {
    std::vector<SampleStats> perFrame;
    std::vector<Image> average;
    SampleStats combined;
};
AnimatedReference animatedReference(Scene& scene, uint32_t first) {
    AnimatedReference out;
    for (uint32_t f = first; f < kAnimatedFrames; ++f) {
        std::vector<Image> images;
        out.perFrame.push_back(pathTracerRun(scene, 48, animatedTime(f), &images).mean);
        if (out.average.empty()) out.average = images;
        else
            for (size_t j = 0; j < images.size(); ++j)
                for (size_t i = 0; i < images[j].rgba.size(); ++i) out.average[j].rgba[i] += images[j].rgba[i];
    }
    const double measured = double(kAnimatedFrames - first);
    for (Image& img : out.average)
        for (float& v : img.rgba) v /= float(measured);
    for (const SampleStats& r : out.perFrame) {
        out.combined.mean += r.mean / measured;
        out.combined.stdError += r.stdError * r.stdError / (measured * measured);
    }
    out.combined.stdError = std::sqrt(out.combined.stdError);
    out.combined.n = out.perFrame[0].n;
    return out;
}

class GhostReSTIRTest : public GpuTest {};

}  // namespace

// The pairwise and defensive pairwise (spatial) and two-technique balance (temporal) weights sum to one, to float
// precision.
TEST_F(GhostReSTIRTest, ResamplingWeightsAreAPartitionOfUnity) {
    const uint32_t count = 65536;
    auto kernel = gpu::ComputePipeline::create(
        device, {fs::path(GHOST_SOURCE_DIR) / "tests/pathtracer/kernels/MisPartition.comp", {}, {}, true}, "MisPartition");
    auto out = device->createBuffer({count * 12, gpu::MemoryType::DeviceLocal, "sums"});
    gpu::ShaderVars vars(kernel);
    vars["Out"] = out;
    vars["pc"]["count"] = count;
    auto cmd = device->createCommandList("mis partition");
    cmd->dispatchThreads(vars, count);
    device->submitAndWait(*cmd);
    std::vector<float> sums(3 * count);
    std::memcpy(sums.data(), device->readback(*out).data(), sums.size() * 4);
    // [2i] pairwise, [2i + 1] balance, [2 count + i] defensive pairwise
    int checked[3] = {0, 0, 0};
    double worst[3] = {0, 0, 0};
    for (uint32_t i = 0; i < count; ++i)
        for (int t = 0; t < 3; ++t) {
            const float s = t < 2 ? sums[2 * i + t] : sums[2 * count + i];
            if (s < 0) continue;
            ++checked[t];
            worst[t] = std::max(worst[t], std::abs(double(s) - 1.0));
        }
    std::printf("[ stats    ] pairwise: %d samples, max |sum - 1| %.2e; balance: %d samples, max %.2e; defensive"
                " pairwise: %d samples, max %.2e\n", checked[0], worst[0], checked[1], worst[1], checked[2], worst[2]);
    for (int t = 0; t < 3; ++t) {
        EXPECT_GT(checked[t], int(count / 2)) << t;
        EXPECT_LT(worst[t], 1e-5) << t;
    }
}

// Initial alone (no reuse: RIS over one path's events, W = wSum / p_hat): every frame is an independent estimate;
// its mean and every 4x4 block match the PathTracer's, under a quad light and under a sky; and the same with
// Initial.paths 3 (RIS over three paths' events, w = p_hat / 3, one dispatch each), which must count three paths
// per pixel and whose per-frame MAPE against the PathTracer's average image must be below 0.85x one path's (three
// independent paths: 1 / sqrt(3) = 0.58x where every path sees the light, measured 0.57x under the sky; nearer 1
// where most paths of a pixel bring nothing, 0.79x under the quad light, since MAPE counts |x - r| / (r + 0.01)).
// Three paths drawn from one stream would give one path's error; a weight without the 1 / N, or a reservoir that
// forgot an earlier dispatch's choice, is biased.
TEST_F(GhostReSTIRTest, InitialAloneIsUnbiased) {
    for (const Lighting& c : kLightings) {
        SCOPED_TRACE(c.name);
        auto scene = lightingScene("restir_initial_", c);
        std::vector<Image> ptImages;
        const PathTracerRun reference = pathTracerRun(*scene, 96, 0.0, &ptImages);
        const Image ptAverage = averageImage(ptImages, 0, ptImages.size());
        double error[2] = {0, 0};
        for (uint32_t paths : {1u, 3u}) {
            SCOPED_TRACE("paths " + std::to_string(paths));
            graph::RenderGraph g = ghostGraph(false, false, false);
            g.overrideProperty({"Initial", "paths", paths, "test"});
            const uint32_t frames = paths == 1 ? 192 : 96;
            GraphRender r = renderGraph(*scene, g, "Shade.color", frames, 11);
            expectNoTrouble(r.metrics);
            EXPECT_EQ(r.metrics["Spatial.neighbourShifts"], 0.0) << "spatial reuse was meant to be off";
            EXPECT_EQ(r.metrics["Initial.paths"], double(paths) * kRes * kRes * frames);
            for (const Image& f : r.frames) error[paths == 1 ? 0 : 1] += mape(f, ptAverage) / double(frames);
            expectUnbiasedFrames(r.frames, reference,
                                 std::string("Initial alone, ") + c.name + ", paths " + std::to_string(paths));
        }
        std::printf("[ stats    ] Initial alone, %s: per-frame MAPE 1 path %.4f, 3 paths %.4f (ratio %.3f)\n", c.name,
                    error[0], error[1], error[1] / error[0]);
        EXPECT_LT(error[1], 0.85 * error[0]);
    }
}

// Spatial reuse only: every frame is an independent estimate of the image.
TEST_F(GhostReSTIRTest, SpatialReuseIsUnbiased) {
    for (const Lighting& c : kLightings) {
        SCOPED_TRACE(c.name);
        auto scene = lightingScene("restir_spatial_", c);
        const PathTracerRun reference = pathTracerRun(*scene, 24);
        // The hybrid shift (the default; in this all-rough medium it reconnects at x_2 wherever the segment is
        // longer than the near-field bound, as the `reconnection` shift would), with the camera segment replayed
        // and copied (cameraShift), and the copy with random replay past x_1; neighbours as partners whose shifts
        // serve both (pairing shared, the default) and, for the first, drawn on the disk by each pixel
        // (independent); and with stochastic density lookups (Initial.lookup), whose draws every forced null and
        // x_k of a shift must read as the stored segment's tentative collisions did.
        struct Case {
            const char *shift, *camera, *pairing, *lookup;
        };
        const Case kShifts[] = {{"hybrid", "replay", "shared", "trilinear"},
                                {"hybrid", "replay", "independent", "trilinear"},
                                {"hybrid", "copy", "shared", "trilinear"},
                                {"replay", "copy", "shared", "trilinear"},
                                {"hybrid", "replay", "shared", "stochastic"},
                                {"hybrid", "copy", "shared", "stochastic"}};
        for (const auto& [shift, camera, pairing, lookup] : kShifts) {
            SCOPED_TRACE(std::string("pairing ") + pairing + ", lookup " + lookup);
            graph::RenderGraph g = ghostGraph(false, true, false, shift, "exact", camera);
            g.overrideProperty({"Spatial", "pairing", pairing, "test"});
            g.overrideProperty({"Initial", "lookup", std::string(lookup), "test"});
            GraphRender r = renderGraph(*scene, g, "Shade.color", 48, 5);
            expectNoTrouble(r.metrics);
            EXPECT_GT(r.metrics["Spatial.neighbourShifts"], 0.0);
            // The Spatial kernel is built for the lookup and camera shift Initial published when the graph
            // compiled: built for others, it would fail every shift.
            EXPECT_GT(r.metrics["Spatial.shift.success"], 0.0);
            if (std::string(shift) == "hybrid") {
                EXPECT_GT(r.metrics["Spatial.reconnectionShifts"], 0.0) << shift;
            }
            if (std::string(camera) == "copy") {
                EXPECT_GT(r.metrics["Spatial.shiftRatio.mapped.lt0.0625"], 0.0);
            }
            std::printf("[ stats    ] %s, %s, camera %s, pairing %s, lookup %s: %.0f neighbour shifts, %.0f of them "
                        "reconnect, %.0f failed\n",
                        c.name, shift, camera, pairing, lookup, r.metrics["Spatial.neighbourShifts"],
                        r.metrics["Spatial.reconnectionShifts"], r.metrics["Spatial.failedShifts"]);
            expectShiftOutcomesAddUp(r.metrics, "Spatial");
            expectUnbiasedFrames(r.frames, reference, std::string("spatial reuse, ") + c.name + ", " + shift +
                                                          " shift, camera " + camera + ", pairing " + pairing +
                                                          ", lookup " + lookup);
        }
    }
}

// Temporal + spatial reuse on a static scene: 24 independent runs (seeds) of 6 frames; the statistic of a run is
// its average image over the last 4 frames (the first two build up history), compared in its mean and per 4x4
// block (block standard errors from 24 runs: Student t with 23 degrees of freedom, about 2.5e-3 family-wise false
// alarm rate at 4.5 se over 16 blocks), for each of the two history sources and for two candidate paths per pixel
// (Initial.paths 2: confidences M of 2 per frame) with the default history, and that as graphs/ghost_restir.json has
// it besides: stochastic density lookups (Initial.lookup) and one neighbour where nothing moved
// (Spatial.stillNeighbours 1 after stillAfter 2 frames: frames 2-5, the measured ones; about 1e-2 for the four
// together).
TEST_F(GhostReSTIRTest, TemporalAndSpatialReuseIsUnbiasedOnAStaticScene) {
    auto scene = loadGpuScene(writeScene("restir_temporal.json", restirScene(kQuadLight)), kRes, kRes);
    const PathTracerRun reference = pathTracerRun(*scene, 24);
    // The history of the next frame's temporal reuse taken before spatial reuse (Temporal.history, as
    // graphs/ghost_restir.json does) and after it (Spatial.reused).
    struct Case {
        const char* history;
        uint32_t paths;
        const char* lookup;
    };
    for (const auto& [history, paths, lookup] : {Case{"temporal", 1, "trilinear"}, Case{"spatial", 1, "trilinear"},
                                                 Case{"temporal", 2, "trilinear"}, Case{"temporal", 2, "stochastic"}}) {
    SCOPED_TRACE(std::string(history) + ", paths " + std::to_string(paths) + ", lookup " + lookup);
    std::vector<double> runs;
    std::vector<Image> runImages;
    double temporalSamples = 0;
    for (uint32_t seed = 0; seed < 24; ++seed) {
        graph::RenderGraph g = ghostGraph(true, true, false, "hybrid", "exact", "", history);
        g.overrideProperty({"Initial", "paths", paths, "test"});
        g.overrideProperty({"Initial", "lookup", std::string(lookup), "test"});
        if (std::string(lookup) == "stochastic") {
            g.overrideProperty({"Spatial", "stillNeighbours", 1u, "test"});
            g.overrideProperty({"Spatial", "stillAfter", 2u, "test"});  // frames 2-5 with one neighbour
        }
        GraphRender r = renderGraph(*scene, g, "Shade.color", 6, 100 + seed);
        expectNoTrouble(r.metrics);
        temporalSamples += r.metrics["Temporal.temporalSamples"];
        runImages.push_back(averageImage(r.frames, 2, r.frames.size()));
        runs.push_back(imageMean(runImages.back()));
    }
    EXPECT_GT(temporalSamples, 0.0) << "temporal reuse never found a previous sample";
    const std::string what = std::string("history ") + history + ", paths " + std::to_string(paths) + ", lookup " + lookup +
                             (std::string(lookup) == "stochastic" ? ", stillNeighbours 1" : "");
    expectSameMean(sampleStats(runs), reference.mean, "temporal + spatial reuse, " + what);
    expectSameBlocks(blockStats(runImages), reference.blocks, "temporal + spatial reuse per block, " + what);
    }
}

// Temporal + spatial reuse while the camera moves and the medium changes every frame (animatedScene: voxels fill
// and empty). Reference: the PathTracer at each frame's time (48 frames of 8 spp each). The per-run means are
// heavy-tailed (rare bright samples with large W), so a run's mean is more often below the true mean than above
// and the standard errors are rough; 4 se is a loose bound here. With previousVolume: exact
// (the default: the previous domain is evaluated with last frame's volume, SceneGpu::bindPrevious) the estimate
// is unbiased: over 24 runs, the mean of frames 2-5 and each of those frames agree with the reference within 4 se
// (plus 1e-3), and every 4x4 block of the runs' average image of frames 2-5 within 4.5 se. previousVolume:
// current (this frame's volume stands in for last frame's, the paper's open option) is measured over the first 12
// seeds and printed, not asserted: its MIS weights are a partition of unity but can give the previous frame weight for paths it could
// not produce (ghost/Temporal.comp). So is Temporal.suffix: cached (the shifts keep the suffix past x_k of the frame
// the sample was drawn in, where the default, auto, traces it again whenever the medium changed). Temporal.mis:
// defensive (the canonical keeps its confidence share, which takes its expected estimate) is asserted as exact is,
// over 24 runs of its own, and so is Initial.lookup: stochastic (each walk's density lookups from a stream of its
// own, which the shifts into the previous domain, evaluated with last frame's volume, draw again).
TEST_F(GhostReSTIRTest, TemporalReuseIsUnbiasedUnderCameraMotionAndAChangingMedium) {
    auto scene = loadGpuScene(writeScene("restir_motion.json", animatedScene()), kRes, kRes);
    constexpr uint32_t kFirst = 2, kRuns = 24;
    const AnimatedReference ref = animatedReference(*scene, kFirst);
    const std::vector<SampleStats>& reference = ref.perFrame;
    const std::vector<Image>& referenceAverage = ref.average;
    const SampleStats& combinedReference = ref.combined;

    std::vector<double> exactRuns;  // per seed, for the paired difference of the modes (same seeds)
    for (const char* option :
         {"previousVolume exact", "previousVolume current", "suffix cached", "mis defensive", "lookup stochastic"}) {
        SCOPED_TRACE(option);
        const std::string name(option);
        const bool exact = name == "previousVolume exact", cachedSuffix = name == "suffix cached";
        const bool defensive = name == "mis defensive", stochastic = name == "lookup stochastic";
        const bool asserted = exact || defensive || stochastic;
        const char* mode = name == "previousVolume current" ? "current" : "exact";
        std::vector<std::vector<double>> perFrame(kAnimatedFrames);
        std::vector<double> runs;
        std::vector<Image> runImages;
        double temporalSamples = 0, changedFrames = 0, previousBytes = 0, retracedFrames = 0;
        // The others are measurements: half the runs, the first seeds of exact's, for the paired difference.
        const uint32_t runCount = asserted ? kRuns : kRuns / 2;
        for (uint32_t seed = 0; seed < runCount; ++seed) {
            graph::RenderGraph g = ghostGraph(true, true, false, "hybrid", mode);
            if (cachedSuffix) g.overrideProperty({"Temporal", "suffix", "cached", "test"});
            if (defensive) g.overrideProperty({"Temporal", "mis", "defensive", "test"});
            if (stochastic) g.overrideProperty({"Initial", "lookup", "stochastic", "test"});
            GraphRender r = renderGraph(*scene, g, "Shade.color", kAnimatedFrames, 300 + seed, animatedTime);
            expectNoTrouble(r.metrics);
            temporalSamples += r.metrics["Temporal.temporalSamples"];
            changedFrames += r.metrics["Temporal.changedVolumeFrames"];
            retracedFrames += r.metrics["Temporal.retracedSuffixFrames"];
            previousBytes = std::max(previousBytes, r.metrics["Temporal.previousVolumeBytes"]);
            for (uint32_t f = kFirst; f < kAnimatedFrames; ++f) perFrame[f].push_back(imageMean(r.frames[f]));
            runImages.push_back(averageImage(r.frames, kFirst, kAnimatedFrames));
            runs.push_back(imageMean(runImages.back()));
        }
        EXPECT_GT(temporalSamples, 0.0);
        EXPECT_GE(changedFrames, double(runCount * (kAnimatedFrames - 1))) << "the medium did not change every frame";
        EXPECT_GT(previousBytes, 0.0) << "no previous volume was kept";
        // suffix auto (the default) traces past x_k in every frame whose medium changed; cached never does.
        EXPECT_EQ(retracedFrames, cachedSuffix ? 0.0 : changedFrames);
        const SampleStats all = sampleStats(runs);
        const double se = std::sqrt(all.stdError * all.stdError + combinedReference.stdError * combinedReference.stdError);
        std::printf("[ stats    ] %s: frames %u-%u mean %.5f +- %.5f vs PathTracer %.5f +- %.5f: bias %+.2f%% "
                    "(z = %.2f); %.0f previous samples, %.0f bytes of last frame's volume kept\n",
                    option, kFirst, kAnimatedFrames - 1, all.mean, all.stdError, combinedReference.mean,
                    combinedReference.stdError, 100.0 * (all.mean / combinedReference.mean - 1.0),
                    (all.mean - combinedReference.mean) / se, temporalSamples, previousBytes);
        for (uint32_t f = kFirst; f < kAnimatedFrames; ++f) {
            const std::string what = name + ", frame " + std::to_string(f);
            if (asserted) expectSameMean(sampleStats(perFrame[f]), reference[f - kFirst], what);
            else {
                const SampleStats a = sampleStats(perFrame[f]);
                const SampleStats& b = reference[f - kFirst];
                std::printf("[ stats    ] %s: ReSTIR %.5f +- %.5f, PathTracer %.5f +- %.5f, bias %+.2f%% (z = %.2f)\n",
                            what.c_str(), a.mean, a.stdError, b.mean, b.stdError, 100.0 * (a.mean / b.mean - 1.0),
                            (a.mean - b.mean) / std::sqrt(a.stdError * a.stdError + b.stdError * b.stdError));
            }
        }
        if (asserted) {
            expectSameMean(all, combinedReference, name + ", frames 2-5");
            expectSameBlocks(blockStats(runImages), blockStats(referenceAverage), name + " per block");
            if (exact) exactRuns = runs;
        } else {
            // Both modes draw the same canonical samples (same seeds): their paired difference shows what evaluating
            // the previous domain with this frame's volume (or keeping the other frame's suffix) changes, with less
            // noise than either against the reference.
            std::vector<double> d;
            for (size_t i = 0; i < runs.size() && i < exactRuns.size(); ++i) d.push_back(runs[i] - exactRuns[i]);
            const SampleStats ds = sampleStats(d);
            std::printf("[ stats    ] %s - previousVolume exact, paired over %zu seeds, frames %u-%u: %+.5f +- %.5f "
                        "(%+.2f%% of the reference, z = %.2f)\n",
                        option, d.size(), kFirst, kAnimatedFrames - 1, ds.mean, ds.stdError, 100.0 * ds.mean / combinedReference.mean,
                        ds.stdError > 0 ? ds.mean / ds.stdError : 0.0);
        }
    }
}

// Temporal + spatial reuse in an emitting medium that changes every frame, under camera motion (emittingScene):
// with the emission events of `Initial.emission: segment` (the default) the whole graph is unbiased, as
// TemporalReuseIsUnbiasedUnderCameraMotionAndAChangingMedium tests it (24 runs: frames 2-5 and each of them within
// 4 se plus 1e-3, every 4x4 block of the runs' average within 4.5 se), and so with `collision` (one event per
// tentative collision, as before 2026-12-25; 12 runs, the same checks). Same seeds: a shift of a segment's emission
// finds it wherever the offset segment's collisions fall, so fewer temporal shifts of the previous sample meet
// another event than with one collision's emission (which needs the offset segment to reach the same collision
// index), and more of them succeed: asserted over the 12 runs both have (measured: 213 against 280 of 14244
// shifts met another event). (With 64 other seeds the segment runs' worst block is at z = 1.96; these 24 seeds'
// is at -4.77, inside the 1e-3 of the block check: the runs' heavy tail.)
TEST_F(GhostReSTIRTest, ReuseIsUnbiasedInAnEmittingMediumWithEitherKindOfEmissionEvent) {
    auto scene = loadGpuScene(writeScene("restir_fire.json", emittingScene()), kRes, kRes);
    constexpr uint32_t kFirst = 2;
    const AnimatedReference ref = animatedReference(*scene, kFirst);
    EXPECT_GT(ref.combined.mean, 0.02) << "the test scene is too dark to test anything";
    std::map<std::string, double> otherEvent, success, shifts;
    for (const char* emission : {"segment", "collision"}) {
        SCOPED_TRACE(emission);
        const std::string name(emission);
        const uint32_t runCount = name == "segment" ? 24u : 12u;
        std::vector<std::vector<double>> perFrame(kAnimatedFrames);
        std::vector<double> runs;
        std::vector<Image> runImages;
        for (uint32_t seed = 0; seed < runCount; ++seed) {
            graph::RenderGraph g = ghostGraph(true, true, false);
            g.overrideProperty({"Initial", "emission", name, "test"});
            GraphRender r = renderGraph(*scene, g, "Shade.color", kAnimatedFrames, 500 + seed, animatedTime);
            expectNoTrouble(r.metrics);
            if (seed < 12) {  // the runs both kinds have
                otherEvent[name] += r.metrics["Temporal.shift.otherEvent"];
                success[name] += r.metrics["Temporal.shift.success"];
                shifts[name] += r.metrics["Temporal.temporalSamples"];
            }
            for (uint32_t f = kFirst; f < kAnimatedFrames; ++f) perFrame[f].push_back(imageMean(r.frames[f]));
            runImages.push_back(averageImage(r.frames, kFirst, kAnimatedFrames));
            runs.push_back(imageMean(runImages.back()));
        }
        for (uint32_t f = kFirst; f < kAnimatedFrames; ++f)
            expectSameMean(sampleStats(perFrame[f]), ref.perFrame[f - kFirst], name + ", frame " + std::to_string(f));
        expectSameMean(sampleStats(runs), ref.combined, name + ", frames 2-5");
        expectSameBlocks(blockStats(runImages), blockStats(ref.average), name + " per block");
    }
    std::printf("[ stats    ] temporal shifts of the previous sample, 12 runs: segment %.0f of %.0f met another event, "
                "%.0f succeeded; collision %.0f of %.0f, %.0f\n", otherEvent["segment"], shifts["segment"],
                success["segment"], otherEvent["collision"], shifts["collision"], success["collision"]);
    EXPECT_EQ(shifts["segment"], shifts["collision"]);  // the same previous samples' pixels (geometry only)
    EXPECT_LT(otherEvent["segment"], otherEvent["collision"]);
    EXPECT_GT(success["segment"], success["collision"]);
}

// No new noise where there was none: where every path through a pixel sees a constant sky through the empty part
// of a volume's box, the pixel's own estimate is exact in every frame, and reuse must leave it so (another pixel's
// W would bring that pixel's noise in). A sphere of medium inside a box that fills the view, under a constant sky;
// the pixels whose whole footprint (9 x 9 camera rays and the four corners', the trilinear density integrated on
// the CPU) meets no density. For a static and a translating camera (about 0.9 pixels per frame), every such pixel of every frame of
// the whole graph (temporal + spatial reuse) equals Initial alone's (same seed), and that is the sky, to 1e-5
// relative (float rounding of the resampling weights where a background pixel reuses its own history). Today's
// code changed up to 0.9x the sky on the shipped smoke scene; deterministic, no statistics.
TEST_F(GhostReSTIRTest, ReuseAddsNoNoiseWherePathsSeeOnlyTheEnvironment) {
    const fs::path vdb = writeVdb("restir_sphere48.vdb", {"density"}, 48, [](const std::string&, int i, int j, int k) {
        const float dx = float(i) - 23.5f, dy = float(j) - 23.5f, dz = float(k) - 23.5f;
        if (dx * dx + dy * dy + dz * dz > 17.f * 17.f) return 0.f;
        return 0.6f + 0.3f * std::sin(0.5f * float(i + 2 * j) + 0.3f * float(k));
    });
    const float sky[3] = {0.6f, 0.7f, 1.0f};
    constexpr uint32_t kSize = 32, kFrames = 8;
    for (const bool moving : {false, true}) {
        SCOPED_TRACE(moving ? "translating camera" : "static camera");
        const std::string camera = moving
            ? R"("camera": {"position": [-0.15, 0.0, 1.9], "target": [-0.15, 0.0, 0.0], "fovY": 26, "keyframes": [)"
              R"({"time": 0.0, "position": [-0.15, 0.0, 1.9], "target": [-0.15, 0.0, 0.0]},)"
              R"({"time": 0.5, "position": [0.15, 0.0, 1.9], "target": [0.15, 0.0, 0.0]}]})"
            : R"("camera": {"position": [0.0, 0.0, 1.9], "target": [0.0, 0.0, 0.0], "fovY": 26})";
        auto scene = loadGpuScene(
            writeScene(std::string("restir_empty_box_") + (moving ? "moving" : "static") + ".json",
                       "{" + camera + ",\n\"volumes\": [{\"name\": \"sphere\", \"file\": \"" + vdb.string() +
                           "\", \"transform\": {\"scale\": 0.0208333, \"translate\": [-0.5, -0.5, -0.5]}, "
                           "\"densityScale\": 6.0, \"albedo\": [0.9, 0.8, 0.7], \"anisotropy\": 0.5}],\n"
                           "\"environment\": {\"color\": [0.6, 0.7, 1.0]},\n"
                           "\"render\": {\"resolution\": [32, 32], \"maxBounces\": 3}\n}\n"),
            kSize, kSize);
        const FrameTime timeOf = [moving](uint32_t f) { return moving ? double(f) / 24.0 : 0.0; };
        graph::RenderGraph initialOnly = ghostGraph(false, false, false);
        GraphRender initial = renderGraph(*scene, initialOnly, "Shade.color", kFrames, 7, timeOf);
        graph::RenderGraph whole = ghostGraph(true, true, false);
        GraphRender reused = renderGraph(*scene, whole, "Shade.color", kFrames, 7, timeOf);
        expectNoTrouble(reused.metrics);
        EXPECT_GT(reused.metrics["Spatial.shift.success"], 0.0) << "no spatial reuse happened at all";
        EXPECT_GT(reused.metrics["Temporal.temporalSamples"], 0.0) << "no temporal reuse happened at all";
        uint32_t empty = 0, changed = 0, skyMismatches = 0;
        double worst = 0;
        for (uint32_t f = 0; f < kFrames; ++f) {
            scene->update(timeOf(f), f);  // the CPU camera at frame f
            for (uint32_t y = 0; y < kSize; ++y)
                for (uint32_t x = 0; x < kSize; ++x) {
                    auto clearRay = [&](const Ray& r) { return integrateRay(*scene, r, 1024).T == 1.0 ? 1.0 : 0.0; };
                    double clear = pixelFootprintMean(*scene, x, y, 9, clearRay);
                    for (int k = 0; k < 4; ++k)
                        clear = std::min(clear, clearRay(scene->camera().primaryRay(float(x + (k & 1)), float(y + (k >> 1)))));
                    if (clear < 1.0) continue;
                    ++empty;
                    const float* a = initial.frames[f].pixel(x, y);
                    const float* b = reused.frames[f].pixel(x, y);
                    for (int c = 0; c < 3; ++c) {
                        if (std::abs(a[c] - sky[c]) > 1e-5f * sky[c]) ++skyMismatches;
                        const double d = std::abs(double(b[c]) - double(a[c])) / double(sky[c]);
                        worst = std::max(worst, d);
                        if (d > 1e-5) {
                            ++changed;
                            break;
                        }
                    }
                }
        }
        std::printf("[ stats    ] %s: %u (pixel, frame) pairs see only the sky; reuse changed %u of them (largest "
                    "change %.3g of the sky)\n", moving ? "translating camera" : "static camera", empty, changed, worst);
        EXPECT_GT(empty, kFrames * 100u) << "the scene has too few pixels that see the sky alone to test anything";
        EXPECT_EQ(skyMismatches, 0u) << "Initial alone is not exact where the paths see only the sky";
        EXPECT_EQ(changed, 0u) << "reuse added noise where the pixel's own estimate had none";
    }
}

// A case where reuse must help (docs/algorithms.md section 6): a volume lit by a small, bright quad light, where a
// path tracer's next-event estimate is noisy. At an equal number of frames (8, one path per pixel each for
// Null-Scattering; the full Ghost graph without accumulation), the mean per-frame MAPE of the last 4 frames
// against a 512-path reference must be below 0.7 of Null-Scattering's. Both are printed.
// The volume under a small, bright quad light at 32x32 (written as `file`), and its 512-path reference image.
std::unique_ptr<Scene> smallLightScene(const std::string& file, Image& reference) {
    const char* smallLight =
        R"("lights": [{"type": "quad", "position": [0.3, 0.9, 0.2], "u": [0.08, 0.0, 0.0], "v": [0.0, 0.0, 0.08], "radiance": [400, 400, 400]}])";
    auto scene = loadGpuScene(writeScene(file, restirScene(smallLight)), 32, 32);
    Properties refProps;
    refProps.set("spp", 32u);
    RenderResult ref = renderPathTracer(*scene, refProps, 16, 501);
    reference = averageImage(ref.frames, 0, ref.frames.size());
    return scene;
}

TEST_F(GhostReSTIRTest, ReuseBeatsOnePathPerPixelAtEqualFrames) {
    Image reference;
    auto scene = smallLightScene("restir_small_light.json", reference);

    Properties one;
    one.set("spp", 1u);
    RenderResult ns = renderPathTracer(*scene, one, 8, 77);
    graph::RenderGraph g = ghostGraph(true, true, false);
    GraphRender gh = renderGraph(*scene, g, "Shade.color", 8, 77);
    expectNoTrouble(gh.metrics);
    double mapeNs = 0, mapeGhost = 0;
    for (size_t f = 4; f < 8; ++f) mapeNs += mape(ns.frames[f], reference) / 4.0, mapeGhost += mape(gh.frames[f], reference) / 4.0;
    std::printf("[ stats    ] per-frame MAPE at 32x32, frames 5-8: Ghost ReSTIR %.3f, Null-Scattering 1 spp %.3f (ratio %.2f)\n",
                mapeGhost, mapeNs, mapeGhost / mapeNs);
    EXPECT_LT(mapeGhost, 0.7 * mapeNs);
}

// Spatial.pairing shared (the default): the neighbours are partners, so each pair's two shifts are traced once and
// serve both pixels. On the small-light scene (32x32, 8 frames, the whole graph, 2 seeds) it must trace between 0.4
// and 0.6 of the shifts of pairing independent (which traces both shifts of each pair at each pixel; exactly one
// half when every neighbour is a technique and every reservoir holds a sample), never read a record of a pixel whose
// partner it is not (pairingMismatches 0, in expectNoTrouble), and not lose per-frame quality for it: its per-frame
// MAPE over frames 5-8 against a 512-path reference at most 1.1 times independent's (the two draw different
// neighbours, so their errors differ by noise). Unbiasedness: SpatialReuseIsUnbiased runs both pairings.
TEST_F(GhostReSTIRTest, SharedPairsTraceEachPairsShiftsOnce) {
    Image reference;
    auto scene = smallLightScene("restir_pairing.json", reference);
    double shifts[2] = {0, 0}, error[2] = {0, 0};
    const char* kPairings[2] = {"shared", "independent"};
    for (int i = 0; i < 2; ++i)
        for (uint32_t seed = 0; seed < 2; ++seed) {
            graph::RenderGraph g = ghostGraph(true, true, false);
            g.overrideProperty({"Spatial", "pairing", kPairings[i], "test"});
            GraphRender r = renderGraph(*scene, g, "Shade.color", 8, 610 + seed);
            expectNoTrouble(r.metrics);
            EXPECT_GT(r.metrics["Spatial.neighbourShifts"], 0.0);
            shifts[i] += r.metrics["Spatial.shifts"];
            for (size_t f = 4; f < 8; ++f) error[i] += mape(r.frames[f], reference) / 8.0;
        }
    std::printf("[ stats    ] Spatial shifts traced: shared %.0f, independent %.0f (ratio %.3f); per-frame MAPE, frames "
                "5-8: shared %.4f, independent %.4f\n",
                shifts[0], shifts[1], shifts[0] / shifts[1], error[0], error[1]);
    EXPECT_GT(shifts[0], 0.4 * shifts[1]);
    EXPECT_LT(shifts[0], 0.6 * shifts[1]);
    EXPECT_LT(error[0], 1.1 * error[1]);
}

// Under camera motion the temporal shift is not the identity: each frame some of the history's shifts fail (the
// replayed path has no such event) and take the history's share of the pixel with them, which a long history
// then spreads over many frames. The defaults cap the history at maxHistoryMoving (5) in such frames and read it
// from the Spatial pass's output (prevReservoirsMoving), so spatial reuse refills what failed. On the moving smoke
// (scenes/smoke_pan.json at 32x32, frames 8-15 of 16) the whole graph's per-frame MAPE must be lower than with the
// static rule in every frame (cap 20, history from the Temporal pass: the code before), paired over 6 fixed seeds, by
// more than 3 standard errors of the paired difference (a one-sided z test; the reuse ablation at 64x64 measured
// 0.140 -> 0.105). The moving rule must have been used in every frame with a history. And the canonical's colour
// share (Spatial.colourVariance 1, the default) must cost at most 2% against colourVariance 0 here, where a shifted
// sample's colour is one path's (reservoirColourPaths about 1): the paired difference of the defaults' error and
// 1.02x colourVariance 0's below 0 by more than 3 standard errors (measured 1.005x). A colour confidence that grew
// under motion as it does under the identity gives the canonical's one-path colour the weight of a history: 1.033x,
// and the test fails.
TEST_F(GhostReSTIRTest, UnderCameraMotionAShortHistoryFedBySpatialReuseLowersTheError) {
    constexpr uint32_t kSize = 32, kFrames = 16, kFirst = 8, kSeeds = 6;
    auto scene = loadGpuScene(fs::path(GHOST_SOURCE_DIR) / "scenes" / "smoke_pan.json", kSize, kSize);
    const FrameTime timeOf = [](uint32_t f) { return double(f) / 24.0; };
    std::vector<Image> references;
    for (uint32_t f = kFirst; f < kFrames; ++f) {
        std::vector<Image> images;
        pathTracerRun(*scene, 32, timeOf(f), &images);  // 32 frames of 8 paths
        references.push_back(averageImage(images, 0, images.size()));
    }
    std::vector<double> diffs, colourDiffs;
    double meanNew = 0, meanOld = 0, meanRho0 = 0;
    for (uint32_t seed = 0; seed < kSeeds; ++seed) {
        double err[3] = {0, 0, 0};
        for (int run = 0; run < 3; ++run) {
            const bool old = run == 1;
            graph::RenderGraph g = ghostGraph(true, true, false, "hybrid", "exact", "", old ? "temporal-only" : "temporal");
            if (old) g.overrideProperty({"Temporal", "maxHistoryMoving", 20.0, "test"});
            if (run == 2) g.overrideProperty(kResamplingShare);
            GraphRender r = renderGraph(*scene, g, "Shade.color", kFrames, 900 + seed, timeOf);
            expectNoTrouble(r.metrics);
            EXPECT_EQ(r.metrics["Temporal.movingFrames"], double(kFrames - 1));
            for (uint32_t f = kFirst; f < kFrames; ++f) err[run] += mape(r.frames[f], references[f - kFirst]) / double(kFrames - kFirst);
        }
        diffs.push_back(err[0] - err[1]);
        colourDiffs.push_back(err[0] - 1.02 * err[2]);
        meanNew += err[0] / kSeeds, meanOld += err[1] / kSeeds, meanRho0 += err[2] / kSeeds;
    }
    const SampleStats d = sampleStats(diffs), c = sampleStats(colourDiffs);
    std::printf("[ stats    ] smoke_pan 32x32, frames %u-%u, per-frame MAPE: defaults %.4f, static rule %.4f; paired "
                "difference %+.4f +- %.4f (z = %.2f); colourVariance 0 %.4f (defaults / it: %.4f; defaults - 1.02x it "
                "%+.4f +- %.4f)\n",
                kFirst, kFrames - 1, meanNew, meanOld, d.mean, d.stdError, d.stdError > 0 ? d.mean / d.stdError : 0.0,
                meanRho0, meanNew / meanRho0, c.mean, c.stdError);
    EXPECT_LT(d.mean, -3.0 * d.stdError);
    EXPECT_LT(c.mean, -3.0 * c.stdError) << "the colour share costs more than 2% under motion";
}

// Under a still camera and medium the temporal shift is the identity (Temporal.staticShift: identity, the default):
// the pass then traces no shift and takes the stored targets as the offsets'. On the static quad-light scene
// (32x32, 8 frames, the whole graph) that must trace nothing in Temporal (Temporal.shifts 0, every frame counted in
// identityFrames) and give the images of tracing both shifts (staticShift: replay, which reproduces each stored
// target up to float rounding: a resampling choice can flip only where a random number falls within that rounding
// of a threshold): at least 99.5% of the pixel values of frames 1-7 within 1e-4 relative of replay's, and the
// frames' mean relative difference below 1e-3. Wrong weights, a lost history or a sample kept from the wrong pixel
// change most pixels. (With Temporal.estimate: sample in both: the expected estimate the identity keeps is a mean over
// the whole history, which a replayed shift cannot know; TheTemporalExpectedEstimateAveragesTheColourOverTheHistory.)
TEST_F(GhostReSTIRTest, UnderAStillCameraTheTemporalShiftIsTheIdentityAndTracesNothing) {
    constexpr uint32_t kSize = 32, kFrames = 8;
    auto scene = loadGpuScene(writeScene("restir_identity.json", restirScene(kQuadLight)), kSize, kSize);
    GraphRender runs[2];
    for (int replay = 0; replay < 2; ++replay) {
        graph::RenderGraph g = ghostGraph(true, true, false);
        if (replay) g.overrideProperty({"Temporal", "staticShift", "replay", "test"});
        // The images of the reservoirs' samples: the expected estimate differs by design (under the identity it
        // averages the colour over the whole history, a replayed shift does not know it is the identity).
        g.overrideProperty({"Temporal", "estimate", "sample", "test"});
        runs[replay] = renderGraph(*scene, g, "Shade.color", kFrames, 4242);
        expectNoTrouble(runs[replay].metrics);
    }
    auto& id = runs[0].metrics;
    auto& re = runs[1].metrics;
    EXPECT_EQ(id["Temporal.identityFrames"], double(kFrames));
    EXPECT_EQ(id["Temporal.shifts"], 0.0);
    EXPECT_GT(id["Temporal.temporalSamples"], 0.5 * kSize * kSize * (kFrames - 1)) << "the history was not reused";
    EXPECT_EQ(re["Temporal.identityFrames"], 0.0);
    EXPECT_GT(re["Temporal.shifts"], 0.0);
    EXPECT_EQ(id["Temporal.temporalSamples"], re["Temporal.temporalSamples"]);
    size_t values = 0, close = 0;
    double relSum = 0;
    for (uint32_t f = 1; f < kFrames; ++f)
        for (uint32_t y = 0; y < kSize; ++y)
            for (uint32_t x = 0; x < kSize; ++x)
                for (int c = 0; c < 3; ++c) {
                    const double a = runs[0].frames[f].pixel(x, y)[c], b = runs[1].frames[f].pixel(x, y)[c];
                    const double rel = std::abs(a - b) / std::max(std::abs(b), 1e-6);
                    ++values;
                    close += rel <= 1e-4 ? 1 : 0;
                    relSum += std::min(rel, 10.0);
                }
    std::printf("[ stats    ] identity vs replayed temporal shift, frames 1-%u: %zu of %zu values within 1e-4, mean "
                "relative difference %.2e; Spatial shifts %.0f / %.0f\n",
                kFrames - 1, close, values, relSum / double(values), id["Spatial.shifts"], re["Spatial.shifts"]);
    EXPECT_GE(double(close), 0.995 * double(values));
    EXPECT_LT(relSum / double(values), 1e-3);
}

// Spatial.stillNeighbours (graphs/ghost_restir.json: 1, after stillAfter 4): in a frame whose camera and medium did
// not change, past the first stillAfter of a run of them, the Spatial pass takes that many neighbours instead of
// `neighbours` (3), as Temporal takes the identity there. On the static quad-light scene (32x32, 6 frames, the whole
// graph) with stillAfter 0 every frame counts in stillNeighbourFrames and the neighbours' shifts fall to between
// 0.2x and 0.45x of the 3-neighbour run's (pairing shared: one shift per pixel and neighbour, 1/3 but for pixels
// whose partner has no sample), and with stillAfter 2 the last 4 frames count; on the scene whose camera moves and
// medium changes every frame (animatedScene) no frame after the first is still, so at most one counts and the
// shifts stay within 10% of the other run's (a rule that read the previous frame's state, or never switched back,
// fails one of the two).
TEST_F(GhostReSTIRTest, WhereNothingMovedSpatialReuseTakesStillNeighbours) {
    constexpr uint32_t kSize = 32, kFrames = 6;
    for (int moving = 0; moving < 2; ++moving) {
        SCOPED_TRACE(moving ? "moving" : "still");
        auto scene = loadGpuScene(writeScene(moving ? "restir_still_n_m.json" : "restir_still_n.json",
                                             moving ? animatedScene() : restirScene(kQuadLight)),
                                  kSize, kSize);
        double shifts[2] = {0, 0}, stillFrames = 0;
        for (int still = 0; still < 2; ++still) {
            graph::RenderGraph g = ghostGraph(true, true, false);
            if (still) g.overrideProperty({"Spatial", "stillNeighbours", 1u, "test"});
            if (still) g.overrideProperty({"Spatial", "stillAfter", 0u, "test"});
            GraphRender r = moving ? renderGraph(*scene, g, "Shade.color", kFrames, 77, animatedTime)
                                   : renderGraph(*scene, g, "Shade.color", kFrames, 77);
            expectNoTrouble(r.metrics);
            shifts[still] = r.metrics["Spatial.neighbourShifts"];
            if (still) stillFrames = r.metrics["Spatial.stillNeighbourFrames"];
            else EXPECT_EQ(r.metrics["Spatial.stillNeighbourFrames"], 0.0) << "stillNeighbours unset";
        }
        std::printf("[ stats    ] %s: neighbour shifts %.0f with stillNeighbours 1, %.0f with 3 (%.3fx); %.0f still "
                    "frames of %u\n", moving ? "moving camera and medium" : "still scene", shifts[1], shifts[0],
                    shifts[1] / shifts[0], stillFrames, kFrames);
        EXPECT_GT(shifts[0], 0.0);
        if (moving) {
            EXPECT_LE(stillFrames, 1.0);
            EXPECT_GT(shifts[1], 0.9 * shifts[0]);
        } else {
            EXPECT_EQ(stillFrames, double(kFrames));
            EXPECT_GT(shifts[1], 0.2 * shifts[0]);
            EXPECT_LT(shifts[1], 0.45 * shifts[0]);
            graph::RenderGraph g = ghostGraph(true, true, false);
            g.overrideProperty({"Spatial", "stillNeighbours", 1u, "test"});
            g.overrideProperty({"Spatial", "stillAfter", 2u, "test"});
            GraphRender r = renderGraph(*scene, g, "Shade.color", kFrames, 77);
            EXPECT_EQ(r.metrics["Spatial.stillNeighbourFrames"], double(kFrames - 2)) << "stillAfter 2";
        }
    }
}

// Two renders of the same seed, the first with an estimate setting under test ("expected") and the second with the one
// it is compared with ("sample": e.g. `estimate: sample`), compared over frames [first, end): the largest per-pixel
// relative difference of luminance (over lit pixels), each frame's MAPE against `reference` and their paired
// difference, and each channel's paired relative difference of the image mean.
struct EstimateComparison {
    std::vector<double> diffs, channel[3];
    double mapeExpected = 0, mapeSample = 0, worstLum = 0;
    size_t lit = 0, frames = 0;
    void add(const GraphRender& expected, const GraphRender& sample, const Image& reference, uint32_t first,
             uint32_t end) {
        for (uint32_t f = first; f < end; ++f) {
            const Image& e = expected.frames[f];
            const Image& c = sample.frames[f];
            double mean[2][3] = {};
            for (uint32_t y = 0; y < e.height; ++y)
                for (uint32_t x = 0; x < e.width; ++x) {
                    const float* a = e.pixel(x, y);
                    const float* b = c.pixel(x, y);
                    const double la = luminance(float3{a[0], a[1], a[2]});
                    const double lb = luminance(float3{b[0], b[1], b[2]});
                    if (lb > 1e-6) ++lit, worstLum = std::max(worstLum, std::abs(la - lb) / lb);
                    for (int k = 0; k < 3; ++k) mean[0][k] += a[k], mean[1][k] += b[k];
                }
            for (int k = 0; k < 3; ++k) channel[k].push_back((mean[0][k] - mean[1][k]) / std::max(mean[1][k], 1e-12));
            const double me = mape(e, reference), ms = mape(c, reference);
            diffs.push_back(me - ms);
            mapeExpected += me, mapeSample += ms, ++frames;
        }
    }
    // More than `minLit` lit pixels; the first render's per-frame MAPE lower than the second's by more than 3
    // standard errors of the paired difference (one-sided z test); with `sameLuminance`, every lit pixel's
    // luminance the same within 1e-4 relative.
    void expectLowerError(size_t minLit, bool sameLuminance) const {
        const SampleStats d = sampleStats(diffs);
        EXPECT_GT(lit, minLit);
        if (sameLuminance) {
            EXPECT_LT(worstLum, 1e-4);
        }
        EXPECT_LT(d.mean, -3.0 * d.stdError);
    }
    // Each channel's image mean the same in both, paired over the frames: |z| < 4 per channel.
    void expectSameChannelMeans() const {
        for (int k = 0; k < 3; ++k) {
            const SampleStats m = sampleStats(channel[k]);
            std::printf("[ stats    ] channel %d: mean relative difference %+.5f +- %.5f\n", k, m.mean, m.stdError);
            EXPECT_LT(std::abs(m.mean), 4.0 * m.stdError + 1e-6) << "channel " << k;
        }
    }
    void print(const char* what) const {
        const SampleStats d = sampleStats(diffs);
        std::printf("[ stats    ] %s: per-frame MAPE expected %.4f, sample %.4f; paired difference %+.4f +- %.4f "
                    "(z = %.2f); largest luminance difference %.2e over %zu lit pixels\n",
                    what, mapeExpected / double(frames), mapeSample / double(frames), d.mean, d.stdError,
                    d.stdError > 0 ? d.mean / d.stdError : 0.0, worstLum, lit);
    }
};

// The sky-lit blob (coloured albedo under a blue sky, 32x32) of the expected-estimate tests and its 512-path
// reference.
std::unique_ptr<Scene> skyLitBlob(const std::string& file, Image& reference) {
    auto scene = loadGpuScene(writeScene(file, restirScene(kLightings[1].json)), 32, 32);
    Properties refProps;
    refProps.set("spp", 32u);
    RenderResult ref = renderPathTracer(*scene, refProps, 16, 733);
    reference = averageImage(ref.frames, 0, ref.frames.size());
    return scene;
}

// For each of `seeds` seeds from `firstSeed`: the graph (Temporal on; Spatial as `spatial`; the overrides `base`)
// as it is and with `other` too (e.g. Spatial.estimate = sample), the same seed for both, compared over frames
// [first, frames); `each` sees every seed's render without `other`.
EstimateComparison compareEstimateSettings(Scene& scene, const Image& reference, bool spatial,
                                           const std::vector<PropertyOverride>& base,
                                           const PropertyOverride& other, uint32_t firstSeed, uint32_t seeds,
                                           uint32_t frames, uint32_t first,
                                           const std::function<void(uint32_t, const GraphRender&)>& each = {}) {
    EstimateComparison cmp;
    for (uint32_t seed = 0; seed < seeds; ++seed) {
        GraphRender runs[2];
        for (int sample = 0; sample < 2; ++sample) {
            graph::RenderGraph g = ghostGraph(true, spatial, false);
            for (const PropertyOverride& o : base) g.overrideProperty(o);
            if (sample) g.overrideProperty(other);
            runs[sample] = renderGraph(scene, g, "Shade.color", frames, firstSeed + seed);
            expectNoTrouble(runs[sample].metrics);
        }
        if (each) each(seed, runs[0]);
        cmp.add(runs[0], runs[1], reference, first, frames);
    }
    return cmp;
}

// The Spatial pass's expected estimate (Spatial.estimate: expected, the default; Shade shows it): the sum of the
// last resampling's candidates' MIS-weighted contributions, the conditional expectation of the chosen sample's
// F * W over the choice, with the canonical's share the resampling's (colourVariance 0; the default's share is
// TheSpatialEstimateTakesItsColourFromTheCanonicalsHistory's). On the sky-lit blob (coloured albedo under a blue
// sky, 32x32, the whole graph, frames 2-7 of 8, 4 fixed seeds) the reservoirs are the same with either setting (same
// seed), so: every pixel's luminance must equal F * W's within 1e-4 relative (the target is luminance, so the choice
// only ever changed the colour), and the per-frame MAPE against a 512-path reference must be lower than with
// estimate: sample, paired over the 24 frames, by more than 3 standard errors of the paired difference (one-sided z
// test). A wrong weight changes the luminance; an estimate that were not the expectation would not lower the error
// in every pairing.
// Without the edge Spatial.estimate -> Shade.estimate, Shade must show the same estimate from the output reservoirs
// (to the half precision of the colour they keep).
TEST_F(GhostReSTIRTest, TheExpectedEstimateKeepsTheLuminanceAndLowersTheColourNoise) {
    constexpr uint32_t kSize = 32, kFrames = 8, kFirst = 2, kSeeds = 4;
    Image reference;
    auto scene = skyLitBlob("restir_expected.json", reference);
    const EstimateComparison cmp = compareEstimateSettings(
        *scene, reference, true, {kResamplingShare}, {"Spatial", "estimate", "sample", "test"}, 610, kSeeds, kFrames,
        kFirst, [&](uint32_t seed, const GraphRender& expected) {
            if (seed != 0) return;
            // Without the edge Shade shows what the output reservoirs keep: the same expected estimate, its
            // colour stored as two halves of its chroma (GhostReservoir.glsl colour), its luminance pHat W.
            graph::RenderGraph g = ghostGraph(true, true, false, "hybrid", "exact", "", "temporal", false);
            g.overrideProperty(kResamplingShare);
            GraphRender unconnected = renderGraph(*scene, g, "Shade.color", kFrames, 610 + seed);
            double worst = 0;
            for (uint32_t f = 0; f < kFrames; ++f)
                for (uint32_t y = 0; y < kSize; ++y)
                    for (uint32_t x = 0; x < kSize; ++x) {
                        const float* a = unconnected.frames[f].pixel(x, y);
                        const float* b = expected.frames[f].pixel(x, y);
                        const double l = luminance(float3{b[0], b[1], b[2]});
                        for (int c = 0; c < 3; ++c)
                            worst = std::max(worst, std::abs(double(a[c]) - b[c]) / (l + b[c] + 1e-12));
                    }
            std::printf("[ stats    ] without the estimate edge: largest difference %.2e of luminance + value\n",
                        worst);
            EXPECT_LT(worst, 2e-3) << "Shade without the estimate edge does not show the reservoirs' estimate";
        });
    cmp.print(("sky-lit blob 32x32, frames " + std::to_string(kFirst) + "-" + std::to_string(kFrames - 1) + ", " +
               std::to_string(kSeeds) + " seeds").c_str());
    cmp.expectLowerError(kSize * kSize, true);
}

// The Temporal pass's expected estimate (Temporal.estimate: expected, the default): under a still camera the
// identity shift's weights are the confidences' ratio whatever the samples, so each candidate's F * W may be replaced
// by its own expected estimate, and the colour becomes a running mean over the whole history (Initial's is the path's
// whole contribution). On the sky-lit blob (+ Temporal alone, Spatial off, 32x32, frames 2-7 of 8, 4 fixed seeds; the
// reservoirs are the same with estimate: sample): every pixel's luminance equals F * W's within 1e-4 relative; the
// per-frame MAPE against a 512-path reference is lower, paired over the 24 frames, by more than 3 standard errors
// (one-sided z test); and the image's mean per channel agrees with estimate: sample's (paired over the frames,
// |z| < 4 per channel: a colour that were not the expectation would move a channel's mean).
TEST_F(GhostReSTIRTest, TheTemporalExpectedEstimateAveragesTheColourOverTheHistory) {
    constexpr uint32_t kSize = 32, kFrames = 8, kFirst = 2, kSeeds = 4;
    Image reference;
    auto scene = skyLitBlob("restir_expected_t.json", reference);
    const EstimateComparison cmp =
        compareEstimateSettings(*scene, reference, false, {}, {"Temporal", "estimate", "sample", "test"}, 640, kSeeds,
                                kFrames, kFirst);
    cmp.print("+ Temporal alone, sky-lit blob 32x32, frames 2-7, 4 seeds");
    cmp.expectLowerError(kSize * kSize, true);
    cmp.expectSameChannelMeans();
}

// Spatial.colourVariance (rho = 1, the default): the pixel's estimate shares itself between the canonical's expected
// estimate (under a still camera the colour averaged over its history, reservoirColourPaths) and the rest of the
// defensive estimator (one path's colour per neighbour) at the share of least variance (ghost/SpatialFinal.comp).
// On the sky-lit blob (the whole graph, 32x32, frames 2-7 of 8, 4 fixed seeds) against colourVariance 0 (the
// resampling's share M_c / M_sum) with the same seed, the reservoirs being the same: the per-frame MAPE against a
// 512-path reference lower, paired over the 24 frames, by more than 3 standard errors (one-sided z test); and each
// channel's image mean the same within 4 standard errors of the paired difference. A share that depends on the
// samples is biased: one that read the colour's confidence only where the reservoir held a sample was 0.3% above in
// every channel (z = 9 to 19) and fails here.
TEST_F(GhostReSTIRTest, TheSpatialEstimateTakesItsColourFromTheCanonicalsHistory) {
    constexpr uint32_t kSize = 32, kFrames = 8, kFirst = 2, kSeeds = 4;
    Image reference;
    auto scene = skyLitBlob("restir_expected_c.json", reference);
    const EstimateComparison cmp = compareEstimateSettings(
        *scene, reference, true, {}, kResamplingShare, 670, kSeeds, kFrames, kFirst);
    cmp.print("whole graph, colourVariance 1 (expected) vs 0 (sample), sky-lit blob 32x32, frames 2-7, 4 seeds");
    cmp.expectLowerError(kSize * kSize, false);
    cmp.expectSameChannelMeans();
}

// The hybrid shift is invertible and its Jacobian reciprocal (docs/algorithms.md section 6), on the GPU over many
// random paths in the heterogeneous medium (Initial's samples, no reuse, so each sample is in the domain it was
// drawn in):
// - the shift of a sample into its own domain reconstructs its reconnection segment: the same n forced nulls and
//   the crossing depth split back into the stream's tau_n and tau_{n+1} (1e-3 relative or 1e-4 absolute), the same
//   target and the same side of the Jacobian (1e-3 relative);
// - a shift to a pixel (3, 2) away and back succeeds both ways (never fails on the way back), returns the same
//   target, and J(u) J(T(u)) = 1 within 1e-4 (float: positions, null products and pdfs are recomputed), over at
//   least 10^4 round trips, a good part of them with a different null count on the offset.
TEST_F(GhostReSTIRTest, HybridShiftIsInvertibleWithReciprocalJacobians) {
    // A denser medium and more bounces than the unbiasedness scenes: most samples are past x_2.
    auto scene = loadGpuScene(writeScene("restir_invert.json", restirScene(kQuadLight, 12.0f, 6)), 64, 64);
    // Both lookups: with stochastic ones every forced null and x_k reads the draw its tentative collision had in the
    // stored segment (the draws permuted as the depths are, volume/Tracking.glsl depthSequenceLookup), which the
    // round trips check.
    for (const char* lookup : {"trilinear", "stochastic"})
    for (const char* camera : {"replay", "copy"}) {
        const char* shift = "hybrid";
        SCOPED_TRACE(std::string(camera) + ", lookup " + lookup);
        graph::RenderGraph g = ghostGraph(false, false, true, shift, "exact", camera);
        g.overrideProperty({"Initial", "lookup", std::string(lookup), "test"});
        GraphRender r = renderGraph(*scene, g, "Shade.color", 30, 17);
        auto& m = r.metrics;
        expectNoTrouble(m);
        std::printf("[ stats    ] %s: %.0f samples, %.0f reconnect (%.0f in their own domain), %.0f round trips of %.0f"
                    " tried, %.0f with n' != n, max |J J' - 1| = %.2e, %.0f segment / %.0f Jacobian / %.0f target mismatches\n",
                    shift, m["Shade.verifiedSamples"], m["Shade.verifiedReconnections"], m["Shade.verifiedOwnDomain"],
                    m["Shade.roundTrips"], m["Shade.roundTripsTried"], m["Shade.roundTripsOtherNulls"],
                    m["Shade.maxReciprocityError"], m["Shade.segmentMismatches"], m["Shade.jacobianMismatches"],
                    m["Shade.targetMismatches"]);
        EXPECT_EQ(m["Shade.verifiedOwnDomain"], m["Shade.verifiedReconnections"]);
        EXPECT_GE(m["Shade.roundTrips"], 1e4);
        // Round trips of reconnecting samples meet other null counts on the way; with the camera segment copied every
        // sample is mapped (most have no reconnection) and the round trips are more than the reconnections.
        EXPECT_GT(m["Shade.roundTripsOtherNulls"], (std::string(camera) == "copy" ? 0.02 : 0.1) * m["Shade.roundTrips"]);
        if (std::string(camera) == "copy") {
            EXPECT_GT(m["Shade.roundTripsTried"], m["Shade.verifiedReconnections"]);
        }
        EXPECT_EQ(m["Shade.roundTripFailures"], 0.0);
        // The copied camera segment's side sums the logs of every null probability from the camera to x_1 (tens
        // of them, |sum| up to tens in this dense medium): float rounding of that sum, recomputed on the way back,
        // reaches a few 1e-4 (measured 1.7e-4), where a reconnection segment's stays near 1e-5.
        EXPECT_LT(m["Shade.maxReciprocityError"], std::string(camera) == "copy" ? 1e-3 : 1e-4);
        // The cached suffix: the shift that stops at x_k finds the target and Jacobian of the one that traces the
        // path to its event (suffixMismatches, 1e-3 relative, is 0: expectNoTrouble), for many samples; the float
        // products differ in the last bits only (measured below 1e-4).
        std::printf("[ stats    ] %.0f cached suffixes checked against a retrace, max relative difference %.2e\n",
                    m["Shade.suffixChecks"], m["Shade.maxSuffixError"]);
        EXPECT_GE(m["Shade.suffixChecks"], 1e3);
        EXPECT_LT(m["Shade.maxSuffixError"], 1e-4);
    }
}

// The target each stage stored is the one a replay at shading finds, on every shipped scene (32x32, 3 frames, the
// full graph with verifyTarget, two candidate paths per pixel and the lookups graphs/ghost_restir.json sets:
// a sample from the second path must carry that path's key, and with `lookup: auto` every scene whose medium does
// not emit draws stochastic lookups, which the replay must draw again); no estimate is non-finite and nothing is
// cut short.
TEST_F(GhostReSTIRTest, StoredTargetsMatchReplayOnShippedScenes) {
    double suffixChecks = 0, stochasticScenes = 0, scenes = 0;
    forEachShippedScene(32, 32, [&](Scene& scene) {
        graph::RenderGraph g = ghostGraph(true, true, true);
        g.overrideProperty({"Initial", "paths", 2u, "test"});
        g.overrideProperty({"Initial", "lookup", std::string("auto"), "test"});
        GraphRender r = renderGraph(scene, g, "Shade.color", 3, 7);
        expectNoTrouble(r.metrics);  // suffixMismatches among them: a cached suffix against a retrace
        EXPECT_GT(r.metrics["Shade.verifiedSamples"], 0.0);
        expectFiniteAndLit(r.frames);
        suffixChecks += r.metrics["Shade.suffixChecks"];
        bool emits = false;
        for (const Volume& v : scene.volumes())
            emits = emits || (v.gpuParams().flags & (kVolumeHasEmission | kVolumeHasTemperature)) != 0;
        EXPECT_EQ(r.metrics["Initial.stochasticLookup"], emits || scene.volumes().empty() ? 0.0 : 1.0);
        stochasticScenes += r.metrics["Initial.stochasticLookup"];
        scenes += 1;
    });
    EXPECT_GT(suffixChecks, 0.0) << "no shipped scene has a sample with a cached suffix";
    EXPECT_GT(stochasticScenes, 0.0) << "no shipped scene drew stochastic lookups";
    EXPECT_LT(stochasticScenes, scenes) << "every shipped scene drew stochastic lookups (the explosion emits)";
}

