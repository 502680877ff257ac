// GBufferTest: the GBuffer pass against the CPU: on a floor quad seen from above at an angle, every pixel's
// position, hit distance, normals, material id and view direction match the CPU camera ray's intersection with the
// plane; pixels above the horizon are misses (background, w = -1, unless a ray through a corner of the pixel hits
// the floor: w = -2); a static camera has zero motion; a pixel seeing a medium is reprojected
// from the depth where its transmittance falls to one half; all of it also with an output at half the camera's
// resolution (the editor's render scale). The background test's cache and its occupancy bits give the answers of
// tracing and integrating every frame.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "GltfWriter.h"
#include "GpuTestEnv.h"
#include "PassLibrary.h"
#include "PathTracerScenes.h"
#include "graph/GraphRunner.h"
#include "scene/SceneGpu.h"

using namespace ghost;
using namespace ghost::test;
namespace fs = std::filesystem;

class GBufferTest : public GpuTest {};

// Renders a frame with both runners and expects every named output bit for bit the same.
template <size_t N>
void renderBothAndCompare(graph::GraphRunner& a, graph::GraphRunner& b, const char* const (&outputs)[N]) {
    a.renderFrame();
    b.renderFrame();
    for (const char* output : outputs) {
        const Image x = a.readOutput(output), y = b.readOutput(output);
        ASSERT_EQ(x.rgba.size(), y.rgba.size());
        EXPECT_EQ(std::memcmp(x.rgba.data(), y.rgba.data(), x.rgba.size() * sizeof(float)), 0) << output;
    }
}

TEST_F(GBufferTest, PrimaryHitsMatchTheCpuCameraAndPlane) {
    gen::GltfWriter gltf;
    gltf.addMaterial("unused", {0.5f, 0.5f, 0.5f}, 1.f);
    int grey = gltf.addMaterial("floor", {0.8f, 0.8f, 0.8f}, 0.5f);
    gltf.addQuad({0.f, 0.f, 0.f}, {4.f, 0.f, 0.f}, {0.f, 0.f, -4.f}, grey);  // y = 0, facing +Y
    const fs::path mesh = testFolder() / "gbuffer_floor.gltf";
    gltf.writeGltf(mesh);
    auto scene = loadGpuScene(writeScene("gbuffer.json", "{\"camera\": {\"position\": [0, 1, 2], \"target\": [0, 0.6, 0], \"fovY\": 60},\n"
                                                         "\"meshes\": [{\"file\": \"" + mesh.string() + "\"}],\n"
                                                         "\"render\": {\"resolution\": [24, 16]}}\n"),
                              24, 16);
    passes::registerBuiltinPasses();
    // At the camera's resolution, and at half of it (the editor's render scale): output pixel (x, y) is camera
    // position ((x + 0.5) s, (y + 0.5) s).
    for (const uint32_t s : {1u, 2u}) {
        SCOPED_TRACE("output at 1/" + std::to_string(s) + " of the camera's resolution");
        const uint32_t W = 24 / s, H = 16 / s;
        graph::RenderGraph g("gbuffer_test");
        g.addPass("G", "GBuffer", {});
        for (const char* f : {"G.posW", "G.normW", "G.faceNormalW", "G.viewW", "G.materialId", "G.motion"})
            g.markOutput(f);
        graph::GraphRunner runner(device, g);
        runner.setResolution(W, H);
        runner.setScene(scene.get());
        for (uint32_t f = 0; f < 2; ++f) {
            scene->gpu()->update(scene->update(0.0, f));
            runner.renderFrame();
        }
        Image pos = runner.readOutput("G.posW"), n = runner.readOutput("G.normW"), view = runner.readOutput("G.viewW");
        Image mat = runner.readOutput("G.materialId"), motion = runner.readOutput("G.motion");
        int hits = 0, misses = 0, footprintHits = 0;
        for (uint32_t y = 0; y < H; ++y)
            for (uint32_t x = 0; x < W; ++x) {
                const Ray r = scene->camera().primaryRay((float(x) + 0.5f) * float(s), (float(y) + 0.5f) * float(s));
                const float t = r.d.y < 0.f ? -r.o.y / r.d.y : -1.f;
                const float3 p = r.o + r.d * t;
                const bool onFloor = t > 0.f && std::abs(p.x) < 1.95f && std::abs(p.z) < 1.95f;
                const bool offFloor = t < 0.f || std::abs(p.x) > 2.05f || std::abs(p.z) > 2.05f;
                SCOPED_TRACE("pixel " + std::to_string(x) + ", " + std::to_string(y));
                EXPECT_NEAR(view.pixel(x, y)[1], -r.d.y, 1e-5f);
                EXPECT_NEAR(motion.pixel(x, y)[0], 0.f, 1e-3f);  // float projection error only
                EXPECT_NEAR(motion.pixel(x, y)[1], 0.f, 1e-3f);
                if (onFloor) {
                    ++hits;
                    EXPECT_NEAR(pos.pixel(x, y)[0], p.x, 1e-4f);
                    EXPECT_NEAR(pos.pixel(x, y)[2], p.z, 1e-4f);
                    EXPECT_NEAR(pos.pixel(x, y)[1], 0.f, 1e-5f);
                    EXPECT_NEAR(pos.pixel(x, y)[3], t, 1e-4f * t);
                    EXPECT_NEAR(n.pixel(x, y)[1], 1.f, 1e-5f);
                    EXPECT_EQ(mat.pixel(x, y)[0],
                              float(scene->mesh().materialIds.front()));  // read back as float(uint)
                } else if (offFloor) {
                    ++misses;
                    // Background (-1) unless a ray through one of the pixel's corners hits the floor (-2: a miss that
                    // is not background); corners within 0.05 of the floor's edge are not judged.
                    int cornerHits = 0, cornerUnclear = 0;
                    for (int k = 0; k < 4; ++k) {
                        const Ray c = scene->camera().primaryRay(float((x + (k & 1)) * s), float((y + (k >> 1)) * s));
                        const float tc = c.d.y < 0.f ? -c.o.y / c.d.y : -1.f;
                        const float3 pc = c.o + c.d * tc;
                        const float edge = std::max(std::abs(pc.x), std::abs(pc.z));
                        if (tc > 0.f && edge < 1.95f)
                            ++cornerHits;
                        else if (tc > 0.f && edge <= 2.05f)
                            ++cornerUnclear;
                    }
                    if (cornerHits > 0) {
                        ++footprintHits;
                        EXPECT_EQ(pos.pixel(x, y)[3], -2.f);
                    } else if (cornerUnclear == 0) {
                        EXPECT_EQ(pos.pixel(x, y)[3], -1.f);
                    }
                    EXPECT_EQ(mat.pixel(x, y)[0], float(0xffffffffu));
                }
            }
        EXPECT_GT(hits, 100 / int(s * s));
        EXPECT_GT(misses, 20 / int(s * s));
        EXPECT_GT(footprintHits, 0) << "no miss pixel had the floor in its footprint: the -2 case went untested";
    }
}

// A pixel that sees a dense medium and no surface is reprojected from where the medium is (the depth where the
// primary ray's transmittance falls to one half), not from a point at infinity: under a camera that translates
// sideways by dx its motion is f dx / z (f: the focal length in pixels, z: that point's view depth), which a point
// at infinity would make zero; a pixel that sees only the environment keeps (nearly) zero motion.
TEST_F(GBufferTest, MotionOfAMediumPixelFollowsTheMedianDepth) {
    const fs::path vdb =
        writeVdb("gbuffer_box.vdb", {"density"}, 16, [](const std::string&, int, int, int) { return 1.0f; });
    const float sigma_t = 40.f;
    auto scene = loadGpuScene(
        writeScene("gbuffer_medium.json",
                   "{\"camera\": {\"position\": [0, 0, 3], \"target\": [0, 0, 0], \"fovY\": 40,\n"
                   "  \"keyframes\": [{\"time\": 0, \"position\": [0, 0, 3], \"target\": [0, 0, 0]},\n"
                   "                 {\"time\": 1, \"position\": [0.4, 0, 3], \"target\": [0.4, 0, 0]}]},\n"
                   "\"volumes\": [{\"file\": \"" +
                       vdb.string() +
                       "\", \"densityScale\": 40, \"transform\": {\"scale\": 0.0625,"
                       " \"translate\": [-0.46875, -0.46875, -0.46875]}}],\n"
                       "\"environment\": {\"color\": [1, 1, 1]}, \"render\": {\"resolution\": [16, 16]}}\n"),
        16, 16);
    passes::registerBuiltinPasses();
    // At the camera's resolution and at half of it (motion in output pixels: half as many).
    for (const uint32_t n : {16u, 8u}) {
        SCOPED_TRACE("output " + std::to_string(n) + "x" + std::to_string(n) + ", camera 16x16");
        graph::RenderGraph g("gbuffer_medium_test");
        g.addPass("G", "GBuffer", {});
        g.markOutput("G.motion");
        graph::GraphRunner runner(device, g);
        runner.setResolution(n, n);
        runner.setScene(scene.get());
        const double times[2] = {0.0, 0.5};
        for (uint32_t f = 0; f < 2; ++f) {
            scene->gpu()->update(scene->update(times[f], f));
            runner.renderFrame();
        }
        const Image motion = runner.readOutput("G.motion");
        const float dx = scene->camera().stateAt(times[1]).position.x - scene->camera().stateAt(times[0]).position.x;
        ASSERT_GT(dx, 0.05f);
        const float focal = 8.f / std::tan(20.f * 3.14159265f / 180.f);
        const float z = 2.5f + std::log(2.f) / sigma_t;  // the front face at z = 0.5, then ln 2 of optical depth
        const float expected = focal * dx / z * float(n) / 16.f;
        for (uint32_t x = n / 2 - 1; x <= n / 2; ++x)
            for (uint32_t y = n / 2 - 1; y <= n / 2; ++y) {
                SCOPED_TRACE("pixel " + std::to_string(x) + ", " + std::to_string(y));
                EXPECT_NEAR(motion.pixel(x, y)[0], expected, 0.03f * expected);
                EXPECT_NEAR(motion.pixel(x, y)[1], 0.f, 0.02f);
            }
        std::printf("[ motion   ] medium pixel: %.4f px (expected f dx / z = %.4f); environment pixel: %.5f px\n",
                    motion.pixel(n / 2, n / 2)[0], expected, motion.pixel(0, 0)[0]);
        EXPECT_NEAR(motion.pixel(0, 0)[0], 0.f, 0.01f);
        EXPECT_NEAR(motion.pixel(0, 0)[1], 0.f, 0.01f);
    }
}

// The background cache (GBuffer `backgroundCache`) and the kept outputs (`keepStill`) change no output: a smoke ball
// in a box under a still camera, then moved, then still again, gives every output (posW, whose w holds the
// background answer, the normals, view directions, material ids and motion) bit for bit as running the whole pass
// every frame; it reads the kept answers in exactly the still frames after a traced one (a re-uploaded volume counts
// as a change) and dispatches nothing in exactly those where last frame's camera did not change either (not the
// first still frame after the move, whose motion vectors still see it). The camera's move changes the answer of
// some pixels, so a cache that ignored the camera would fail here, and one that ignored last frame's camera would
// keep the move's motion vectors in frame 4.
TEST_F(GBufferTest, BackgroundCacheGivesTheTracedAnswers) {
    const fs::path vdb = writeVdb("gbuffer_ball.vdb", {"density"}, 16, [](const std::string&, int x, int y, int z) {
        const float dx = x - 7.5f, dy = y - 7.5f, dz = z - 7.5f;
        return dx * dx + dy * dy + dz * dz < 16.f ? 1.0f : 0.0f;
    });
    auto scene = loadGpuScene(
        writeScene("gbuffer_ball.json",
                   "{\"camera\": {\"position\": [0, 0, 2], \"target\": [0, 0, 0], \"fovY\": 40,\n"
                   "  \"keyframes\": [{\"time\": 0, \"position\": [0, 0, 2], \"target\": [0, 0, 0]},\n"
                   "                 {\"time\": 1, \"position\": [0.6, 0, 2], \"target\": [0.6, 0, 0]}]},\n"
                   "\"volumes\": [{\"file\": \"" +
                       vdb.string() +
                       "\", \"densityScale\": 20, \"transform\": {\"scale\": 0.0625,"
                       " \"translate\": [-0.5, -0.5, -0.5]}}],\n"
                       "\"environment\": {\"color\": [1, 1, 1]}, \"render\": {\"resolution\": [24, 24]}}\n"),
        24, 24);
    passes::registerBuiltinPasses();
    graph::RenderGraph cached("gbuffer_cached"), traced("gbuffer_traced");
    cached.addPass("G", "GBuffer", {});
    traced.addPass("G", "GBuffer", Properties(nlohmann::json{{"backgroundCache", false}, {"keepStill", false}}));
    const char* outputs[] = {"G.posW", "G.normW", "G.faceNormalW", "G.viewW", "G.materialId", "G.motion"};
    for (graph::RenderGraph* g : {&cached, &traced})
        for (const char* output : outputs) g->markOutput(output);
    graph::GraphRunner a(device, cached), b(device, traced);
    for (graph::GraphRunner* r : {&a, &b}) {
        r->setResolution(24, 24);
        r->setScene(scene.get());
    }
    // Frames 0-2 still, 3 moved, 4 still, 5 with a volume re-uploaded (an edited medium), 6 still.
    const double times[] = {0.0, 0.0, 0.0, 0.5, 0.5, 0.5, 0.5};
    std::vector<float> firstW;
    int changedByMove = 0, background = 0, notBackground = 0;
    for (uint32_t f = 0; f < 7; ++f) {
        SCOPED_TRACE("frame " + std::to_string(f));
        SceneChanges changes = scene->update(times[f], f);
        if (f == 5) changes.volumeParams = true;
        scene->gpu()->update(changes);
        renderBothAndCompare(a, b, outputs);
        const Image posW = a.readOutput("G.posW");
        for (uint32_t i = 0; i < 24 * 24; ++i) {
            const float w = posW.rgba[i * 4 + 3];
            if (f == 0) {
                firstW.push_back(w);
                background += w == -1.f, notBackground += w == -2.f;
            }
            if (f == 3) changedByMove += w != firstW[i];
        }
    }
    std::printf("[ cache    ] frame 0: %d background, %d other misses; the move changed %d pixels\n", background,
                notBackground, changedByMove);
    EXPECT_GT(background, 0);
    EXPECT_GT(notBackground, 0);
    EXPECT_GT(changedByMove, 0);
    const auto metrics = cached.passInstance("G")->metrics();
    EXPECT_EQ(metrics.at("frames"), 7.0);
    EXPECT_EQ(metrics.at("backgroundReusedFrames"), 4.0);  // frames 1, 2, 4 and 6
    EXPECT_EQ(metrics.at("keptFrames"), 3.0);              // frames 1, 2 and 6
    EXPECT_EQ(traced.passInstance("G")->metrics().at("backgroundReusedFrames"), 0.0);
    EXPECT_EQ(traced.passInstance("G")->metrics().at("keptFrames"), 0.0);
}

// The background test from the majorant's occupancy bits gives the answers of the test that integrates the grid
// along every ray: a soup of single voxels (many edges, rays in every direction between them) under a camera that
// moves, the G-buffer's outputs compared bit for bit with the same scene loaded without the bits, every frame. Many
// of the background pixels' centre rays cross majorant cells above zero (counted on the CPU), so the bits decide
// them, not the majorant; bits that forgot a dual cell of a voxel (no widening) or set a neighbour's fail here.
TEST_F(GBufferTest, BackgroundFromTheOccupancyBitsIsTheGridsAnswer) {
    const fs::path vdb = writeVdb("gbuffer_soup.vdb", {"density"}, 16, [](const std::string&, int x, int y, int z) {
        const uint32_t h = (uint32_t(x) * 73856093u) ^ (uint32_t(y) * 19349663u) ^ (uint32_t(z) * 83492791u);
        return (h % 29u) == 0u ? 1.0f : 0.0f;
    });
    const std::string json =
        "{\"camera\": {\"position\": [0.3, 0.2, 1.3], \"target\": [0, 0, 0], \"fovY\": 50,\n"
        "  \"keyframes\": [{\"time\": 0, \"position\": [0.3, 0.2, 1.3], \"target\": [0, 0, 0]},\n"
        "                 {\"time\": 1, \"position\": [-0.4, 0.3, 1.2], \"target\": [0.05, 0, 0]}]},\n"
        "\"volumes\": [{\"file\": \"" +
        vdb.string() +
        "\", \"densityScale\": 20, \"transform\": {\"scale\": 0.0625, \"translate\": [-0.5, -0.5, -0.5]}}],\n"
        "\"environment\": {\"color\": [1, 1, 1]}, \"render\": {\"resolution\": [40, 40]}}\n";
    const fs::path file = writeScene("gbuffer_soup.json", json);
    auto withBits = loadGpuScene(file, 40, 40);
    SceneLoadOptions o;
    o.volume.waitForFrames = true;
    o.volume.maxGridBytes = gpuDevice()->info().maxStorageBufferRange;
    o.volume.occupancyBits = false;
    auto withoutBits = Scene::load(file, o);
    withoutBits->camera().setResolution(40, 40);
    SceneGpu::attach(gpuDevice(), *withoutBits);
    ASSERT_TRUE(withBits->volumes()[0].frame().majorant->hasOccupancy());
    ASSERT_FALSE(withoutBits->volumes()[0].frame().majorant->hasOccupancy());

    passes::registerBuiltinPasses();
    graph::RenderGraph ga("gbuffer_bits"), gb("gbuffer_grid");
    const char* outputs[] = {"G.posW", "G.normW", "G.viewW", "G.materialId", "G.motion"};
    for (graph::RenderGraph* g : {&ga, &gb}) {
        g->addPass("G", "GBuffer", Properties(nlohmann::json{{"backgroundCache", false}, {"keepStill", false}}));
        for (const char* output : outputs) g->markOutput(output);
    }
    graph::GraphRunner a(device, ga), b(device, gb);
    a.setResolution(40, 40), b.setResolution(40, 40);
    a.setScene(withBits.get()), b.setScene(withoutBits.get());
    const MajorantGrid& majorant = *withBits->volumes()[0].frame().majorant;
    int background = 0, notBackground = 0, decidedByBits = 0;
    for (uint32_t f = 0; f < 3; ++f) {
        SCOPED_TRACE("frame " + std::to_string(f));
        const double time = 0.5 * f;
        withBits->gpu()->update(withBits->update(time, f));
        withoutBits->gpu()->update(withoutBits->update(time, f));
        renderBothAndCompare(a, b, outputs);
        const Image posW = a.readOutput("G.posW");
        for (uint32_t y = 0; y < 40; ++y)
            for (uint32_t x = 0; x < 40; ++x) {
                const float w = posW.pixel(x, y)[3];
                background += w == -1.f, notBackground += w == -2.f;
                if (w != -1.f) continue;
                // Index space: world * 16 + 8. Does the centre ray pass a majorant cell above zero?
                const Ray r = withBits->camera().primaryRay(float(x) + 0.5f, float(y) + 0.5f);
                bool crosses = false;
                for (float t = 0.f; t < 4.f && !crosses; t += 0.002f) {
                    const float3 p = r.o + r.d * t;
                    crosses = majorant.lookup({p.x * 16.f + 8.f, p.y * 16.f + 8.f, p.z * 16.f + 8.f}) > 0.f;
                }
                decidedByBits += crosses;
            }
    }
    std::printf("[ bits     ] 3 frames: %d background pixels (%d of them through majorant cells above zero), %d other "
                "misses\n", background, decidedByBits, notBackground);
    EXPECT_GT(notBackground, 100);
    EXPECT_GT(decidedByBits, 30);
}
