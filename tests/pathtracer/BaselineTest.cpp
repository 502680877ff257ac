// BaselineTest: the Baseline (Lin et al. 2021's volumetric ReSTIR, method baseline of the GhostReSTIR passes;
// docs/algorithms.md sections 3 and 6):
// - without reuse (temporal and spatial off) it is unbiased: RIS with the approximate target T* and the retargeting
//   to T~ leave W an unbiased contribution weight, and Shade evaluates F with the exact T. Its mean matches the
//   Null-Scattering PathTracer's at the same bounce limit in every 8x8 block, on the default scene (surfaces, a
//   quad light, a sky) and on an emissive volume, in single scattering and with multiple scattering (every vertex
//   of a candidate path a candidate; paths stored as directions and distances);
// - passes that disagree on maxBounces (the reservoir's size) are refused with both sizes named;
// - the conservative grid works: two one-voxel sheets at grid positions where the normal mip 1 would be zero over
//   the outer eighth of their trilinear optical depth still receive all their light (a non-conservative T* would
//   lose about 12.5% there, far outside the test's interval);
// - with reuse, its bias against the PathTracer is measured and printed per shipped scene (not asserted: the
//   depth-conversion shift under camera motion, and everything else the release does, are what they are).
// Statistics: frames without reuse are independent, so the per-frame block means give the standard error; with
// reuse, independent runs (seeds) give it. Each block check is |difference| < 4 combined standard errors (two-sided
// 99.994% per block for normal means; 99.9% for 16 blocks together) plus 1e-4 relative. Seeds are fixed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "GpuTestEnv.h"
#include "PassLibrary.h"
#include "PathTracerScenes.h"
#include "core/Error.h"
#include "graph/GraphRunner.h"
#include "scene/SceneGpu.h"

using namespace ghost;
using namespace ghost::test;
namespace fs = std::filesystem;

namespace {

constexpr uint32_t kRes = 32, kBlock = 8;
constexpr uint32_t kBiasBounces = 2;  // multiple scattering at the suite's time (4 costs about 2x more)

// The Baseline graph of graphs/baseline.json without accumulation (output: Shade.color), with `bounces`
// scattering vertices per path on all four passes.
graph::RenderGraph baselineGraph(bool temporal, bool spatial, uint32_t bounces) {
    passes::registerBuiltinPasses();
    graph::RenderGraph g("baseline_test");
    Properties method;
    method.set("method", std::string("baseline"));
    method.set("maxBounces", bounces);
    g.addPass("GBuffer", "GBuffer", Properties());
    g.addPass("Initial", "GhostReSTIR-Initial", method);
    Properties tp = method;
    tp.set("enabled", temporal);
    tp.set("maxHistory", 4.0f);
    tp.set("maxHistoryMoving", 4.0f);
    g.addPass("Temporal", "GhostReSTIR-Temporal", tp);
    Properties sp = method;
    sp.set("enabled", spatial);
    sp.set("neighbours", 3u);
    sp.set("radius", 10.0f);
    g.addPass("Spatial", "GhostReSTIR-Spatial", sp);
    g.addPass("Shade", "GhostReSTIR-Shade", method);
    g.addEdge("GBuffer.motion", "Temporal.motion");
    g.addEdge("GBuffer.posW", "Spatial.posW");
    g.addEdge("Initial.reservoirs", "Temporal.reservoirs");
    g.addEdge("Temporal.reservoirs", "Spatial.reservoirs");
    g.addEdge("Spatial.reused", "Temporal.prevReservoirs", true);
    g.addEdge("Spatial.reused", "Shade.reservoirs");
    g.markOutput("Shade.color");
    return g;
}

// Mean of the grey value over pixels [x0, x0 + w) x [y0, y0 + h).
double regionMean(const Image& img, uint32_t x0, uint32_t y0, uint32_t w, uint32_t h) {
    double s = 0;
    for (uint32_t y = y0; y < y0 + h; ++y)
        for (uint32_t x = x0; x < x0 + w; ++x) {
            const float* p = img.pixel(x, y);
            s += (double(p[0]) + double(p[1]) + double(p[2])) / 3.0;
        }
    return s / double(w * h);
}

// Per 8x8 block, the statistics of its per-frame means.
std::vector<SampleStats> blockStats(const std::vector<Image>& frames) {
    std::vector<SampleStats> out;
    for (uint32_t by = 0; by < kRes / kBlock; ++by)
        for (uint32_t bx = 0; bx < kRes / kBlock; ++bx) {
            std::vector<double> means;
            for (const Image& img : frames) means.push_back(regionMean(img, bx * kBlock, by * kBlock, kBlock, kBlock));
            out.push_back(sampleStats(means));
        }
    return out;
}

// (a - b) / combined standard error; 0 where both are exact (a block that sees only the sky).
double zScore(const SampleStats& a, const SampleStats& b) {
    const double se = std::sqrt(a.stdError * a.stdError + b.stdError * b.stdError);
    return se > 1e-6 * std::abs(b.mean) ? (a.mean - b.mean) / se : 0.0;
}

// Every block of the Baseline (no reuse) agrees with the PathTracer at one bounce; prints the worst block.
void expectBlocksMatch(const std::vector<Image>& baseline, const std::vector<Image>& reference,
                       const std::string& what) {
    auto a = blockStats(baseline), b = blockStats(reference);
    double worst = 0;
    size_t worstBlock = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        const double se = std::sqrt(a[i].stdError * a[i].stdError + b[i].stdError * b[i].stdError);
        EXPECT_LT(std::abs(a[i].mean - b[i].mean), 4.0 * se + 1e-4 * std::abs(b[i].mean))
            << what << ", block " << i << ": Baseline " << a[i].mean << " +- " << a[i].stdError << ", PathTracer "
            << b[i].mean << " +- " << b[i].stdError;
        if (std::abs(zScore(a[i], b[i])) > worst) worst = std::abs(zScore(a[i], b[i])), worstBlock = i;
    }
    std::vector<double> ma, mb;
    for (const Image& img : baseline) ma.push_back(regionMean(img, 0, 0, kRes, kRes));
    for (const Image& img : reference) mb.push_back(regionMean(img, 0, 0, kRes, kRes));
    const SampleStats sa = sampleStats(ma), sb = sampleStats(mb);
    std::printf(
        "[ stats    ] %s: image mean Baseline %.5f +- %.5f (n %zu), PathTracer %.5f +- %.5f (n %zu), z = %.2f; "
        "%zu blocks, max |z| = %.2f (block %zu: %.5f +- %.5f vs %.5f +- %.5f)\n",
        what.c_str(), sa.mean, sa.stdError, sa.n, sb.mean, sb.stdError, sb.n, zScore(sa, sb), a.size(), worst, worstBlock,
        a[worstBlock].mean, a[worstBlock].stdError, b[worstBlock].mean, b[worstBlock].stdError);
}

// The PathTracer at `bounces` scattering vertices, `frames` frames of 8 paths per pixel.
std::vector<Image> pathTracerReference(Scene& scene, uint32_t frames, uint32_t bounces = 1) {
    Properties p;
    p.set("spp", 8u);
    p.set("maxBounces", bounces);
    RenderResult pt = renderPathTracer(scene, p, frames, 91);
    EXPECT_EQ(pt.truncatedPaths, 0.0);
    return pt.frames;
}

// A Baseline render without reuse: every frame independent.
std::vector<Image> baselineWithoutReuse(Scene& scene, uint32_t frames, uint32_t seed, uint32_t bounces = 1) {
    graph::RenderGraph g = baselineGraph(false, false, bounces);
    GraphRender r = renderGraph(scene, g, "Shade.color", frames, seed);
    expectNoTrouble(r.metrics);
    EXPECT_EQ(r.metrics["Initial.pixels"], double(frames * kRes * kRes));
    return r.frames;
}

fs::path emissiveBlob() {
    static fs::path p =
        writeVdb("baseline_emissive.vdb", {"density", "emission"}, 16, [](const std::string& g, int i, int j, int k) {
            const float x = (float(i) - 7.5f) / 8.f, y = (float(j) - 7.5f) / 8.f, z = (float(k) - 7.5f) / 8.f;
            const float r2 = x * x + y * y + z * z;
            if (r2 > 1.f) return 0.f;
            if (g == "emission") return (1.f - r2) * (0.5f + 0.5f * std::sin(2.1f * float(i)));
            return 0.4f + 0.4f * std::cos(0.9f * float(j) + 0.4f * float(k));
        });
    return p;
}

// The emissive blob under a sky, seen from the front, at `bounces` scattering vertices (the scene's maxBounces).
fs::path emissiveBlobScene(uint32_t bounces) {
    const std::string json =
        "{\"camera\": {\"position\": [0.0, 0.2, 2.4], \"target\": [0.0, 0.0, 0.0], \"fovY\": 30},\n"
        "\"volumes\": [{\"name\": \"blob\", \"file\": \"" +
        emissiveBlob().string() +
        "\", \"emissionGrid\": \"emission\", \"emissionScale\": 3.0, \"emissionColor\": [1.0, 0.6, 0.3], "
        "\"transform\": {\"scale\": 0.0625, \"translate\": [-0.5, -0.5, -0.5]}, \"densityScale\": 6.0, "
        "\"albedo\": [0.7, 0.7, 0.7], \"anisotropy\": 0.4}],\n"
        "\"environment\": {\"color\": [0.3, 0.4, 0.6]},\n\"render\": {\"resolution\": [32, 32], \"maxBounces\": " +
        std::to_string(bounces) + "}\n}\n";
    return writeScene("baseline_emissive_" + std::to_string(bounces) + ".json", json);
}

// Two one-voxel sheets (x index 1 and 12, so the padded level 0 starts at x = 0 and each sheet's trilinear tent
// reaches into a mip-1 cell whose normal average is zero).
fs::path thinSheets() {
    static fs::path p = writeVdb("baseline_sheets.vdb", {"density"}, 16, [](const std::string&, int i, int j, int k) {
        return (i == 1 || i == 12) && j >= 2 && j <= 13 && k >= 2 && k <= 13 ? 1.f : 0.f;
    });
    return p;
}

class BaselineTest : public GpuTest {};

}  // namespace

// Without reuse the Baseline is unbiased: the default scene (surfaces, quad light, sky) and an emissive volume
// under a sky, block by block.
TEST_F(BaselineTest, WithoutReuseMatchesThePathTracerPerBlock) {
    {
        SCOPED_TRACE("default scene");
        auto scene = loadGpuScene(fs::path(GHOST_SOURCE_DIR) / "scenes/default.json", kRes, kRes);
        expectBlocksMatch(baselineWithoutReuse(*scene, 256, 5), pathTracerReference(*scene, 96),
                          "default scene, no reuse");
    }
    {
        SCOPED_TRACE("emissive volume");
        auto scene = loadGpuScene(emissiveBlobScene(1), kRes, kRes);
        expectBlocksMatch(baselineWithoutReuse(*scene, 256, 6), pathTracerReference(*scene, 96),
                          "emissive volume, no reuse");
    }
}

// With multiple scattering and no reuse the Baseline is still unbiased: every vertex of a candidate path is a
// candidate (its emission or its light sample), each traversal estimating all path lengths. The default scene at 3
// vertices (fog bounced off the floor and the objects, surface to surface, the quad light and sky by NEE only) and
// the emissive blob at 4 (emission seen after bounces, Russian roulette at the third vertex with albedo 0.7).
TEST_F(BaselineTest, MultipleScatteringWithoutReuseMatchesThePathTracerPerBlock) {
    {
        SCOPED_TRACE("default scene, 3 bounces");
        auto scene = loadGpuScene(fs::path(GHOST_SOURCE_DIR) / "scenes/default.json", kRes, kRes);
        expectBlocksMatch(baselineWithoutReuse(*scene, 256, 15, 3), pathTracerReference(*scene, 96, 3),
                          "default scene, 3 bounces, no reuse");
    }
    {
        SCOPED_TRACE("emissive volume, 4 bounces");
        auto scene = loadGpuScene(emissiveBlobScene(4), kRes, kRes);
        std::vector<Image> single = pathTracerReference(*scene, 24, 1), reference = pathTracerReference(*scene, 96, 4);
        expectBlocksMatch(baselineWithoutReuse(*scene, 256, 16, 4), reference, "emissive volume, 4 bounces, no reuse");
        // The test sees multiple scattering: the longer paths add more than 4 standard errors of the mean.
        std::vector<double> a, b;
        for (const Image& img : single) a.push_back(regionMean(img, 0, 0, kRes, kRes));
        for (const Image& img : reference) b.push_back(regionMean(img, 0, 0, kRes, kRes));
        const SampleStats sa = sampleStats(a), sb = sampleStats(b);
        EXPECT_GT(sb.mean - sa.mean, 4.0 * std::sqrt(sa.stdError * sa.stdError + sb.stdError * sb.stdError))
            << "1 bounce " << sa.mean << ", 4 bounces " << sb.mean;
    }
}

// The reservoirs hold 12 bytes per extra bounce, so the four passes must agree on maxBounces: a graph where they do
// not is refused before anything renders, naming both fields and their sizes.
TEST_F(BaselineTest, PassesThatDisagreeOnMaxBouncesAreRefused) {
    auto scene = loadGpuScene(fs::path(GHOST_SOURCE_DIR) / "scenes/default.json", kRes, kRes);
    graph::RenderGraph g = baselineGraph(true, true, 3);
    Properties initial;
    initial.set("method", std::string("baseline"));
    initial.set("maxBounces", 5u);
    g.setPassProperties("Initial", initial);
    graph::GraphRunner runner(gpuDevice(), g);
    runner.setResolution(kRes, kRes);
    runner.setScene(scene.get());
    try {
        runner.renderFrame();
        FAIL() << "a graph whose passes disagree on maxBounces compiled";
    } catch (const Error& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("'Initial.reservoirs' has 84-byte elements"), std::string::npos) << msg;
        EXPECT_NE(msg.find("'Temporal.reservoirs' expects 60"), std::string::npos) << msg;
    }
}

// The conservative grid keeps every part of a thin feature reachable by distance sampling: the sheets receive all
// their light. The interval is checked to be tight enough to see the eighth of the optical depth a normal mip-1
// T* would miss.
TEST_F(BaselineTest, ConservativeGridKeepsThinFeaturesLit) {
    const std::string json =
        "{\"camera\": {\"position\": [-2.5, 0.0, 0.0], \"target\": [0.0, 0.0, 0.0], \"fovY\": 20},\n"
        "\"volumes\": [{\"name\": \"sheets\", \"file\": \"" +
        thinSheets().string() +
        "\", \"transform\": {\"scale\": 0.0625, \"translate\": [-0.5, -0.5, -0.5]}, \"densityScale\": 5.0, "
        "\"albedo\": [0.9, 0.9, 0.9], \"anisotropy\": 0.0}],\n"
        "\"environment\": {\"color\": [0.6, 0.7, 1.0]},\n\"render\": {\"resolution\": [32, 32], \"maxBounces\": "
        "1}\n}\n";
    auto scene = loadGpuScene(writeScene("baseline_sheets.json", json), kRes, kRes);
    std::vector<Image> baseline = baselineWithoutReuse(*scene, 256, 8),
                       reference = pathTracerReference(*scene, 96);
    expectBlocksMatch(baseline, reference, "thin sheets, no reuse");
    // The scattered light alone (the sky seen through the sheets is subtracted: T = exp(-tau) is the same for
    // both), over the central 16x16 pixels where the sheets cover the view.
    std::vector<double> a, b;
    for (const Image& img : baseline) a.push_back(regionMean(img, 8, 8, 16, 16));
    for (const Image& img : reference) b.push_back(regionMean(img, 8, 8, 16, 16));
    const SampleStats sa = sampleStats(a), sb = sampleStats(b);
    const double se = std::sqrt(sa.stdError * sa.stdError + sb.stdError * sb.stdError);
    EXPECT_GT(sa.mean, 0.0);
    EXPECT_LT(std::abs(sa.mean - sb.mean), 4.0 * se) << "Baseline " << sa.mean << ", PathTracer " << sb.mean;
    // Light scattered by the sheets: what reaches the camera beyond the sky attenuated by them, which is at least
    // the sky times (1 - T) times the albedo's share; a 12.5% loss of it must lie outside 4 standard errors.
    const double sky = (0.6 + 0.7 + 1.0) / 3.0, T = std::exp(-2.0 * 5.0 / 16.0);
    const double scattered = sb.mean - sky * T;
    std::printf(
        "[ stats    ] sheets, centre: Baseline %.5f +- %.5f, PathTracer %.5f +- %.5f, scattered light %.5f, "
        "4 se = %.1f%% of it\n",
        sa.mean, sa.stdError, sb.mean, sb.stdError, scattered, 100.0 * 4.0 * se / scattered);
    EXPECT_GT(scattered, 0.0);
    EXPECT_LT(4.0 * se, 0.125 * scattered) << "the test could not see a non-conservative grid's loss";
}

// With temporal and spatial reuse the Baseline's bias against the PathTracer (the same bounces: the scene's, at
// most kBiasBounces for the suite's time) is measured on every shipped scene and printed; only cleanliness is
// asserted. At 16x16 (the suite's time), runs: 6 independent runs
// (seeds; one runner, history reset between runs, so the kernels are built once) of 6 frames, the statistic of a
// run the mean of its last 4 frames (the first two build up history); the PathTracer 12 frames of 8 paths.
TEST_F(BaselineTest, ReuseBiasIsMeasuredOnShippedScenes) {
    constexpr uint32_t res = 16, runs = 6, frames = 6;
    forEachShippedScene(res, res, [](Scene& scene) {
        const uint32_t bounces = std::min(scene.desc().render.maxBounces, kBiasBounces);
        graph::RenderGraph g = baselineGraph(true, true, bounces);
        graph::GraphRunner runner(gpuDevice(), g);
        runner.setResolution(res, res);
        runner.setScene(&scene);
        std::vector<double> means;
        for (uint32_t run = 0; run < runs; ++run) {
            runner.setSeed(200 + run);
            runner.resetHistory();
            double s = 0;
            for (uint32_t f = 0; f < frames; ++f) {
                scene.gpu()->update(scene.update(0.0, f));
                runner.renderFrame();
                const Image img = runner.readOutput("Shade.color");
                expectFiniteAndLit({img});
                if (f >= 2) s += regionMean(img, 0, 0, res, res);
            }
            means.push_back(s / double(frames - 2));
        }
        std::map<std::string, double> metrics;
        for (const auto& pp : runner.plan()->passes())
            for (const auto& [key, value] : pp.pass->metrics()) metrics[pp.name + "." + key] = value;
        expectNoTrouble(metrics);
        EXPECT_GT(metrics["Spatial.neighbourShifts"], 0.0);
        std::vector<double> ref;
        for (const Image& img : pathTracerReference(scene, 12, bounces)) ref.push_back(regionMean(img, 0, 0, res, res));
        const SampleStats a = sampleStats(means), b = sampleStats(ref);
        std::printf("[ bias     ] %s, %u bounces: Baseline with reuse %.5f +- %.5f (%zu runs), PathTracer %.5f +- %.5f, bias %+.2f%%, "
                    "z = %.2f (temporal samples %.0f, neighbour shifts %.0f)\n",
                    scene.desc().sourceFile.filename().string().c_str(), bounces, a.mean, a.stdError, a.n, b.mean, b.stdError,
                    b.mean > 0 ? 100.0 * (a.mean - b.mean) / b.mean : 0.0, zScore(a, b), metrics["Temporal.temporalSamples"],
                    metrics["Spatial.neighbourShifts"]);
        std::fflush(stdout);
    });
}
