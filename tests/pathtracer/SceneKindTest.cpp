// SceneKindTest: kernels built for the kind of scene they trace (SceneGpu.h sceneKernelDefines). A scene without
// triangles gets kernels without the BVH traversal (GHOST_SCENE_NO_TRIANGLES), one whose volumes do not emit
// kernels without the emission lookups (GHOST_SCENE_NO_MEDIUM_EMISSION); they must render the very image the
// whole kernels render, every tracing pass of the three methods' graphs must use them, a runner moved to a scene
// of another kind must rebuild them, and SceneGpu::bind must refuse one bound to a scene it was not built for.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "GpuTestEnv.h"
#include "PassLibrary.h"
#include "PathTracerScenes.h"
#include "core/Error.h"
#include "graph/GraphFile.h"
#include "graph/GraphRunner.h"
#include "scene/SceneGpu.h"

using namespace ghost;
using namespace ghost::test;
namespace fs = std::filesystem;

namespace {

constexpr uint32_t kRes = 24;

// A medium under a quad light and a sky: no triangles (the quad is a light, not a surface). The camera moves (frame f
// at time f / 24), so that Ghost ReSTIR's temporal pass shifts rather than keeping the identity.
fs::path volumeOnlyScene() {
    static fs::path p = [] {
        const fs::path vdb = writeVdb("kind_blob.vdb", {"density"}, 16, [](const std::string&, int i, int j, int k) {
            return 0.5f + 0.45f * std::sin(0.7f * float(i)) * std::cos(0.5f * float(j)) * std::sin(0.9f * float(k));
        });
        return writeScene("kind_volume.json",
                          "{\"camera\": {\"position\": [0.0, 0.3, 2.6], \"target\": [0.0, 0.0, 0.0], \"fovY\": 28,\n"
                          "  \"keyframes\": [{\"time\": 0.0, \"position\": [0.0, 0.3, 2.6], \"target\": [0.0, 0.0, 0.0]},\n"
                          "                {\"time\": 0.25, \"position\": [0.5, 0.45, 2.5], \"target\": [0.05, 0.0, 0.0]}]},\n"
                          "\"volumes\": [{\"name\": \"blob\", \"file\": \"" + vdb.string() +
                          "\", \"transform\": {\"scale\": 0.0625, \"translate\": [-0.5, -0.5, -0.5]}, \"densityScale\": 4.0,"
                          " \"albedo\": [0.9, 0.7, 0.5], \"anisotropy\": 0.6}],\n"
                          "\"lights\": [{\"type\": \"quad\", \"position\": [0.0, 0.75, 0.0], \"u\": [0.5, 0.0, 0.0], "
                          "\"v\": [0.0, 0.0, 0.5], \"radiance\": [12, 12, 12]}],\n"
                          "\"environment\": {\"color\": [0.3, 0.4, 0.5]},\n"
                          "\"render\": {\"resolution\": [24, 24], \"maxBounces\": 4}\n}\n");
    }();
    return p;
}

// An emitting medium (a temperature grid, blackbody emission) under a sky, no triangles; the camera moves as above.
fs::path emittingScene() {
    static fs::path p = [] {
        const fs::path vdb = writeVdb("kind_fire.vdb", {"density", "temperature"}, 16,
                                      [](const std::string& grid, int i, int j, int k) {
            const float dx = float(i) - 7.5f, dy = float(j) - 7.5f, dz = float(k) - 7.5f;
            const float r = std::sqrt(dx * dx + dy * dy + dz * dz);
            if (r > 7.0f) return 0.0f;
            return grid == "density" ? 0.6f : 1.0f - r / 7.0f;
        });
        return writeScene("kind_fire.json",
                          "{\"camera\": {\"position\": [0.0, 0.3, 2.6], \"target\": [0.0, 0.0, 0.0], \"fovY\": 28,\n"
                          "  \"keyframes\": [{\"time\": 0.0, \"position\": [0.0, 0.3, 2.6], \"target\": [0.0, 0.0, 0.0]},\n"
                          "                {\"time\": 0.25, \"position\": [-0.4, 0.2, 2.5], \"target\": [0.0, 0.05, 0.0]}]},\n"
                          "\"volumes\": [{\"name\": \"fire\", \"file\": \"" + vdb.string() +
                          "\", \"temperatureGrid\": \"temperature\", \"temperatureScale\": 2500.0, \"temperatureOffset\": 500.0,"
                          " \"transform\": {\"scale\": 0.0625, \"translate\": [-0.5, -0.5, -0.5]}, \"densityScale\": 4.0,"
                          " \"albedo\": [0.5, 0.5, 0.5]}],\n"
                          "\"environment\": {\"color\": [0.1, 0.1, 0.15]},\n"
                          "\"render\": {\"resolution\": [24, 24], \"maxBounces\": 4}\n}\n");
    }();
    return p;
}

fs::path defaultScene() { return fs::path(GHOST_SOURCE_DIR) / "scenes/default.json"; }  // triangles, a fog

std::vector<std::string> defineNames(const Scene* scene) {
    std::vector<std::string> names;
    for (const auto& d : sceneKernelDefines(scene)) names.push_back(d.name);
    return names;
}

fs::path shippedGraph(const std::string& name) { return fs::path(GHOST_SOURCE_DIR) / "graphs" / (name + ".json"); }

bool sameBits(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height && a.rgba.size() == b.rgba.size() &&
           std::memcmp(a.rgba.data(), b.rgba.data(), a.rgba.size() * sizeof(float)) == 0;
}

struct KindRun {
    std::vector<Image> frames;
    std::vector<std::string> kindKernels;  // SceneGpu::kindKernelsBound after the run
};

// `frames` frames of a shipped graph on a freshly loaded scene, with specialization on or off.
KindRun renderShipped(const std::string& graph, const fs::path& sceneFile, bool specialize, uint32_t frames) {
    passes::registerBuiltinPasses();
    setSceneKernelSpecialization(specialize);
    auto scene = loadGpuScene(sceneFile, kRes, kRes);
    graph::RenderGraph g = graph::loadGraph(shippedGraph(graph));
    GraphRender r = renderGraph(*scene, g, g.outputs().front().str(), frames, 5,
                                [](uint32_t f) { return double(f) / 24.0; });
    setSceneKernelSpecialization(true);
    return {r.frames, scene->gpu()->kindKernelsBound()};
}

bool anyNamed(const std::vector<std::string>& names, const std::string& part) {
    return std::any_of(names.begin(), names.end(), [&](const std::string& n) { return n.find(part) != std::string::npos; });
}

class SceneKind : public GpuTest {};

}  // namespace

TEST_F(SceneKind, DefinesFollowTheScene) {
    setSceneKernelSpecialization(true);
    auto volume = loadGpuScene(volumeOnlyScene(), kRes, kRes);
    auto fire = loadGpuScene(emittingScene(), kRes, kRes);
    auto surfaces = loadGpuScene(defaultScene(), kRes, kRes);
    ASSERT_EQ(volume->mesh().triangleCount(), 0u);
    ASSERT_GT(surfaces->mesh().triangleCount(), 0u);
    using V = std::vector<std::string>;
    EXPECT_EQ(defineNames(volume.get()), (V{kSceneNoTrianglesDefine, kSceneNoMediumEmissionDefine}));
    EXPECT_EQ(defineNames(fire.get()), (V{kSceneNoTrianglesDefine}));
    EXPECT_EQ(defineNames(surfaces.get()), (V{kSceneNoMediumEmissionDefine}));
    EXPECT_TRUE(defineNames(nullptr).empty());
    setSceneKernelSpecialization(false);
    EXPECT_TRUE(defineNames(volume.get()).empty());
    setSceneKernelSpecialization(true);
}

// The three methods' graphs (and the G-buffer and Initial, Temporal, Spatial, Shade passes under them) on a scene of
// each kind (no triangles, no emission; no triangles; no emission): the specialized kernels give every frame bit
// for bit (the code they drop is code no ray of the scene runs), and each tracing pass ran one.
TEST_F(SceneKind, SpecializedKernelsRenderTheWholeKernelsImage) {
    const std::vector<std::pair<std::string, std::vector<std::string>>> graphs = {
        {"null_scattering", {"PathTracer/PathTracer.comp"}},
        {"ghost_restir", {"GBuffer/GBuffer.comp", "ghost/Initial.comp", "ghost/Temporal.comp", "ghost/Spatial.comp"}},
        {"baseline", {"baseline/BaselineInitial.comp", "baseline/BaselineTemporal.comp",
                      "baseline/BaselineSpatial.comp", "baseline/BaselineShade.comp"}},
    };
    for (const fs::path& sceneFile : {volumeOnlyScene(), emittingScene(), defaultScene()})
    for (const auto& [graph, tracing] : graphs) {
        SCOPED_TRACE(graph + " on " + sceneFile.filename().string());
        const KindRun whole = renderShipped(graph, sceneFile, false, 3);
        const KindRun kind = renderShipped(graph, sceneFile, true, 3);
        EXPECT_TRUE(whole.kindKernels.empty());
        for (const std::string& k : tracing) {
            if (k == "ghost/Temporal.comp" && sceneFile == defaultScene()) continue;  // a still camera: the identity
            EXPECT_TRUE(anyNamed(kind.kindKernels, k)) << k << " not specialized";
        }
        ASSERT_EQ(whole.frames.size(), kind.frames.size());
        for (size_t f = 0; f < whole.frames.size(); ++f) EXPECT_TRUE(sameBits(whole.frames[f], kind.frames[f])) << "frame " << f;
        double sum = 0;
        for (float x : kind.frames.back().rgba) sum += x;
        EXPECT_GT(sum, 0.0);  // a lit image, not two black ones
    }
}

// A runner that rendered a scene without triangles or emission and is then given one with triangles, or one that
// emits, recompiles, and its passes build kernels for the new scene's kind: the image equals a fresh runner's (with
// the first scene's kernels kept, bind would refuse them).
TEST_F(SceneKind, ARunnerMovedToASceneOfAnotherKindRebuildsItsKernels) {
    passes::registerBuiltinPasses();
    setSceneKernelSpecialization(true);
    auto volume = loadGpuScene(volumeOnlyScene(), kRes, kRes);
    for (const fs::path& next : {defaultScene(), emittingScene()}) {
        auto other = loadGpuScene(next, kRes, kRes);
        for (const char* graph : {"null_scattering", "ghost_restir", "baseline"}) {
            SCOPED_TRACE(std::string(graph) + " to " + next.filename().string());
            graph::RenderGraph g = graph::loadGraph(shippedGraph(graph));
            const std::string out = g.outputs().front().str();
            graph::GraphRunner runner(gpuDevice(), g);
            runner.setResolution(kRes, kRes);
            runner.setSeed(5);
            runner.setScene(volume.get());
            volume->gpu()->update(volume->update(0.0, 0));
            runner.renderFrame();
            runner.setScene(other.get());
            other->gpu()->update(other->update(0.0, 0));
            ASSERT_NO_THROW(runner.renderFrame());
            const Image moved = runner.readOutput(out);

            graph::RenderGraph fresh = graph::loadGraph(shippedGraph(graph));
            GraphRender r = renderGraph(*other, fresh, out, 1, 5);
            EXPECT_TRUE(sameBits(moved, r.frames.back()));
        }
    }
}

namespace {

// The G-buffer's kernel built with `define` (or whole, with none), labelled `label`.
gpu::ComputePipelinePtr gbufferKernel(const char* define, const std::string& label) {
    std::vector<gpu::ShaderDefine> defines;
    if (define) defines.push_back({define, ""});
    return gpu::ComputePipeline::create(
        gpuDevice(), {fs::path(GHOST_SOURCE_DIR) / "passes/GBuffer/GBuffer.comp", defines, {}, true}, label);
}

// Binding `define`'s kernel to `scene` throws an error naming the kernel, the scene file and the define.
void expectRefused(Scene& scene, const char* define) {
    const std::string label = std::string("GBuffer built with ") + define;
    gpu::ShaderVars vars(gbufferKernel(define, label));
    try {
        scene.gpu()->bind(vars);
        ADD_FAILURE() << label << " bound to " << scene.desc().sourceFile;
    } catch (const Error& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find(label), std::string::npos) << msg;
        EXPECT_NE(msg.find(scene.desc().sourceFile.filename().string()), std::string::npos) << msg;
        EXPECT_NE(msg.find(std::string("(") + define + ")"), std::string::npos) << msg;
    }
}

}  // namespace

// A kernel built for a scene without triangles bound to one with them, and one built for a medium that does not emit
// bound to one that does: refused. Built whole, the kernel binds to both.
TEST_F(SceneKind, BindRefusesAKernelBuiltForAnotherKindOfScene) {
    auto surfaces = loadGpuScene(defaultScene(), kRes, kRes);
    auto fire = loadGpuScene(emittingScene(), kRes, kRes);
    expectRefused(*surfaces, kSceneNoTrianglesDefine);
    expectRefused(*fire, kSceneNoMediumEmissionDefine);
    gpu::ShaderVars whole(gbufferKernel(nullptr, "GBuffer whole"));
    EXPECT_NO_THROW(surfaces->gpu()->bind(whole));
    EXPECT_NO_THROW(fire->gpu()->bind(whole));
}
