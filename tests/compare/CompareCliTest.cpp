// End-to-end: ghost-compare as a user runs it: bad input is refused before anything renders; a tiny comparison
// writes results and report files whose numbers agree with its EXRs; equal time picks Null-Scattering's paths
// per pixel from measured GPU times; auto references are cached and invalidated by a changed scene or asset.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include "CompareRun.h"
#include "GpuTestEnv.h"
#include "core/File.h"
#include "core/Image.h"

using namespace ghost;
namespace fs = std::filesystem;

namespace {

void expectRefused(const test::ProgramResult& r, const std::string& message, const fs::path& out) {
    EXPECT_NE(r.code, 0) << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << "expected '" << message << "' in:\n" << r.output;
    // Nothing rendered: no progress line of a frame, no results.
    EXPECT_EQ(r.output.find(": frame 1/"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out / "results.json"));
}

double cpuMape(const Image& x, const Image& r) {
    double sum = 0;
    for (size_t i = 0; i < x.rgba.size(); ++i)
        if (i % 4 != 3) sum += std::abs(x.rgba[i] - r.rgba[i]) / (r.rgba[i] + 0.01);
    return sum / (3.0 * x.width * x.height);
}

std::vector<std::vector<std::string>> readCsv(const fs::path& file) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(readTextFile(file));
    for (std::string line; std::getline(in, line);) {
        std::vector<std::string> cells;
        std::istringstream ls(line);
        for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
        rows.push_back(cells);
    }
    return rows;
}

}  // namespace

TEST(GhostCompare, BadInputIsRefusedBeforeRendering) {
    const fs::path dir = test::tempDir("compare_bad"), out = dir / "out";
    const std::string base = "--scene " + test::defaultScene() + " --res 16x16 --frames 1 --out " + out.string() + " ";
    expectRefused(test::runCompare(base + "--graphs nope"), "unknown graph 'nope' (graphs in ", out);
    expectRefused(test::runCompare(base + "--graphs nope"), "null_scattering, reference", out);
    expectRefused(test::runCompare("--scene /nonexistent/scene.json --graphs null_scattering --out " + out.string()),
                  "scene file '/nonexistent/scene.json' not found", out);
    expectRefused(test::runCompare(base + "--graphs null_scattering --set PathTracer.spq=3"),
                  "pass 'PathTracer' (PathTracer): unknown property 'spq'", out);
    expectRefused(test::runCompare(base + "--graphs null_scattering --set PathTracer.spp=0"), "property 'spp'", out);
    expectRefused(test::runCompare(base + "--graphs null_scattering --set Nope.x=1"),
                  "--set Nope.x=1: no method graph has a pass 'Nope'", out);
    expectRefused(test::runCompare(base + "--frobnicate"), "unknown option '--frobnicate'", out);
    expectRefused(test::runCompare(base + "--graphs null_scattering --reference-set PathTracer"),
                  "option --reference-set: expected PASS.PROPERTY=VALUE", out);
    expectRefused(test::runCompare(base + "--graphs null_scattering --reference-set Nope.maxBounces=1"), "Nope", out);
    expectRefused(test::runCompare(base + "--graphs null_scattering --reference-set PathTracer.maxBounces=-2"),
                  "maxBounces", out);
    expectRefused(test::runCompare(base + "--graphs null_scattering --equal-time --equal-frames"),
                  "--equal-time and --equal-frames exclude each other", out);
    expectRefused(test::runCompare(base + "--graphs null_scattering --reference /nonexistent.exr"),
                  "file '/nonexistent.exr' not found", out);
    const fs::path small = test::writeGreyReference(dir, 8, 0.5f);
    expectRefused(test::runCompare(base + "--graphs null_scattering --reference " + small.string()),
                  "'" + small.string() + "' is 8x8, the comparison renders 16x16", out);
    // A reference with a NaN or a negative texel (MAPE nan or negative, marked best, exit 0 before).
    for (const float bad : {std::nanf(""), -0.5f}) {
        Image ref(16, 16, 0.25f);
        ref.pixel(3, 5)[1] = bad;
        const fs::path file = dir / (std::isnan(bad) ? "nan.exr" : "negative.exr");
        writeExr(file, ref);
        expectRefused(test::runCompare(base + "--graphs null_scattering --reference " + file.string()),
                      "option --reference: '" + file.string() + "': texel (3, 5) channel G is " +
                          (std::isnan(bad) ? "nan" : "-0.5") + "; expected finite, non-negative radiance",
                      out);
    }
    // --frames counts from 1: -1 and 0 are refused alike.
    for (const char* frames : {"-1", "0"})
        expectRefused(test::runCompare("--scene " + test::defaultScene() + " --graphs null_scattering --frames " +
                                       frames + " --out " + out.string()),
                      std::string("option --frames: expected a positive integer, got '") + frames + "'", out);
    // A scene file with a bad key names the file and the key.
    writeTextFile(dir / "bad_scene.json", R"({"camera": {"fovY": "wide"}})");
    expectRefused(test::runCompare("--scene " + (dir / "bad_scene.json").string() + " --graphs null_scattering --out " +
                                   out.string()),
                  "bad_scene.json", out);
    expectRefused(test::runCompare("--graphs null_scattering --out " + out.string()), "--scene FILE is required", out);
}

TEST(GhostCompare, TinyComparisonWritesResultsThatMatchItsImages) {
    const fs::path dir = test::tempDir("compare_tiny"), out = dir / "out";
    auto r = test::runTinyComparison(dir);
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("report: "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("| default | null_scattering | 1 |"), std::string::npos) << r.output;

    auto j = test::readResults(out);
    EXPECT_EQ(j["mode"], "equal frames");
    ASSERT_EQ(j["scenes"].size(), 1u);
    const auto& scene = j["scenes"][0];
    EXPECT_EQ(scene["name"], "default");
    ASSERT_EQ(scene["methods"].size(), 1u);
    const auto& m = scene["methods"][0];
    EXPECT_EQ(m["name"], "null_scattering");
    EXPECT_EQ(m["spp"], 1);
    ASSERT_EQ(m["frames"].size(), 2u);
    const Image ref = readExr(out / scene["references"][0]["exr"].get<std::string>());
    for (const auto& f : m["frames"]) {
        const double mape = f["mape"], relmse = f["relmse"], gpu = f["gpu_ms"];
        EXPECT_TRUE(std::isfinite(mape) && std::isfinite(relmse)) << f;
        EXPECT_GT(gpu, 0.0) << f;
        EXPECT_TRUE(f["pass_gpu_ms"].contains("PathTracer")) << f;
        // The reported MAPE is ErrorMeasure's over the frame's EXR and the reference.
        const Image frame = readExr(out / f["exr"].get<std::string>());
        EXPECT_NEAR(mape, cpuMape(frame, ref), 1e-4 * std::max(1.0, mape)) << f;
    }
    // Two frames of one path per pixel differ (the per-frame estimate, not an accumulation of both).
    EXPECT_NE(m["frames"][0]["mape"], m["frames"][1]["mape"]);

    auto rows = readCsv(out / "results.csv");
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(rows[0][0], "scene");
    EXPECT_EQ(rows[0][4], "mape");
    for (int f = 0; f < 2; ++f) {
        EXPECT_EQ(rows[1 + f][0], "default");
        EXPECT_EQ(rows[1 + f][1], "null_scattering");
        EXPECT_EQ(rows[1 + f][2], std::to_string(f));
        EXPECT_NEAR(std::stod(rows[1 + f][4]), m["frames"][f]["mape"].get<double>(), 1e-6);
    }
    for (const char* file : {"report.md", "report.html", "default/methods/null_scattering.png", "default/reference.png",
                             "default/reference_crop0.png", "default/methods/null_scattering_error.png",
                             "default/methods/null_scattering_crop0.png", "default/methods/null_scattering_crop1.png",
                             "default/mape_per_frame.png", "default/mape_vs_time.png",
                             "default/methods/null_scattering/frame_001.exr", "default/reference/frame_000.exr"})
        EXPECT_TRUE(fs::is_regular_file(out / file)) << file;
    const std::string md = readTextFile(out / "report.md");
    EXPECT_NE(md.find("| default | null_scattering | 1 | **"), std::string::npos) << md;
    EXPECT_NE(md.find("- reference: the given EXR "), std::string::npos) << md;
    EXPECT_EQ(md.find("? paths per pixel"), std::string::npos) << md;
}

TEST(GhostCompare, EqualTimeMatchesTheOtherMethodsGpuTime) {
    // A stand-in for a ReSTIR method of known cost: the Null-Scattering graph at 4 paths per pixel. Equal time
    // must then give null_scattering about 4 (timings on a shared CPU are noisy: within 2..10).
    const fs::path dir = test::tempDir("compare_equal_time"), out = dir / "out";
    std::string graph = readTextFile(std::string(GHOST_SOURCE_DIR) + "/graphs/null_scattering.json");
    graph.replace(graph.find("\"spp\": 1"), 8, "\"spp\": 4");
    graph.replace(graph.find("\"name\": \"null_scattering\""), 25, "\"name\": \"four_spp\"");
    writeTextFile(dir / "four_spp.json", graph);
    const fs::path ref = test::writeGreyReference(dir, 32, 0.25f);
    auto r = test::runCompare("--scene " + test::defaultScene() + " --graphs " + (dir / "four_spp.json").string() +
                              ",null_scattering --res 32x32 --frames 4 --reference " + ref.string() + " --out " +
                              out.string());
    ASSERT_EQ(r.code, 0) << r.output;
    auto j = test::readResults(out);
    const auto& et = j["scenes"][0]["equal_time"];
    EXPECT_EQ(j["mode"], "equal time");
    EXPECT_EQ(et["matched"], "four_spp");
    EXPECT_GT(et["target_gpu_ms"].get<double>(), 0.0);
    ASSERT_GE(et["calibrations"].size(), 1u);
    EXPECT_EQ(et["calibrations"][0]["spp"], 1);
    // Calibrated over the run's own frame times (frame f at f / 24 s), not its first one held still: a playing
    // sequence costs more per path than a still frame.
    const std::vector<double> times = et["calibrations"][0]["times"].get<std::vector<double>>();
    ASSERT_EQ(times.size(), 4u) << et;
    for (size_t f = 0; f < times.size(); ++f) EXPECT_NEAR(times[f], double(f) / 24.0, 1e-9) << et;
    const uint32_t spp = et["spp"];
    EXPECT_GE(spp, 2u) << et;
    EXPECT_LE(spp, 10u) << et;
    EXPECT_EQ(j["scenes"][0]["methods"][1]["spp"], spp);
    EXPECT_NE(r.output.find("equal time with four_spp"), std::string::npos) << r.output;
    // The measured ratio is printed; off by more than 10%, the run is calibrated again from itself and one more run.
    const size_t measured = r.output.find("/null_scattering: measured ");
    ASSERT_NE(measured, std::string::npos) << r.output;
    EXPECT_NE(r.output.find("x the target", measured), std::string::npos) << r.output;
}

TEST(GhostCompare, EqualTimeMatchesEachOtherMethodWhenThereAreSeveral) {
    // Two stand-ins of known cost (2 and 6 paths per pixel): null_scattering runs once per method, each entry
    // at about that method's paths per pixel (noisy timings on a shared CPU: a factor 2 either way).
    const fs::path dir = test::tempDir("compare_equal_time_each"), out = dir / "out";
    const std::string base = readTextFile(std::string(GHOST_SOURCE_DIR) + "/graphs/null_scattering.json");
    for (const auto& [name, spp] : {std::pair<std::string, int>{"two_spp", 2}, {"six_spp", 6}}) {
        std::string graph = base;
        graph.replace(graph.find("\"spp\": 1"), 8, "\"spp\": " + std::to_string(spp));
        graph.replace(graph.find("\"name\": \"null_scattering\""), 25, "\"name\": \"" + name + "\"");
        writeTextFile(dir / (name + ".json"), graph);
    }
    const fs::path ref = test::writeGreyReference(dir, 32, 0.25f);
    auto r = test::runCompare("--scene " + test::defaultScene() + " --graphs " + (dir / "two_spp.json").string() + "," +
                              (dir / "six_spp.json").string() + ",null_scattering --res 32x32 --frames 4 --reference " +
                              ref.string() + " --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.output;
    auto j = test::readResults(out);
    const auto& methods = j["scenes"][0]["methods"];
    ASSERT_EQ(methods.size(), 4u) << methods;
    EXPECT_EQ(methods[2]["name"], "null_scattering@two_spp");
    EXPECT_EQ(methods[3]["name"], "null_scattering@six_spp");
    EXPECT_EQ(methods[2]["equal_time_with"], "two_spp");
    EXPECT_EQ(methods[3]["equal_time_with"], "six_spp");
    const auto& times = j["scenes"][0]["equal_times"];
    ASSERT_EQ(times.size(), 2u) << times;
    const uint32_t two = times[0]["spp"], six = times[1]["spp"];
    EXPECT_GE(two, 1u) << times;
    EXPECT_LE(two, 4u) << times;
    EXPECT_GE(six, 3u) << times;
    EXPECT_LE(six, 12u) << times;
    EXPECT_GT(six, two) << "the costlier method buys Null-Scattering more paths\n" << times;
    EXPECT_EQ(methods[3]["spp"], six);
    EXPECT_NE(r.output.find("null_scattering@six_spp: equal time with six_spp"), std::string::npos) << r.output;
    const std::string md = readTextFile(out / "report.md");
    EXPECT_NE(md.find("null_scattering@two_spp at "), std::string::npos) << md;
    EXPECT_NE(md.find("null_scattering@six_spp at "), std::string::npos) << md;
}

TEST(GhostCompare, AutoReferenceIsCachedAndInvalidatedBySceneAndAssetChanges) {
    const fs::path dir = test::tempDir("compare_cache"), cache = dir / "cache";
    fs::remove_all(cache);
    // The default scene with its ground glTF copied beside it, so the test can change an asset.
    std::string scene = readTextFile(test::defaultScene());
    const std::string gltfRef = "${GENERATED}/default_ground.gltf";
    scene.replace(scene.find(gltfRef), gltfRef.size(), (dir / "ground.gltf").string());
    writeTextFile(dir / "scene.json", scene);
    std::string gltf = readTextFile(fs::path(GHOST_GENERATED_DIR) / "default_ground.gltf");
    writeTextFile(dir / "ground.gltf", gltf);
    fs::copy_file(fs::path(GHOST_GENERATED_DIR) / "default_ground.bin", dir / "default_ground.bin",
                  fs::copy_options::overwrite_existing);

    auto run = [&](const std::string& name) {
        const fs::path out = dir / name;
        auto r = test::runCompare(
            "--scene " + (dir / "scene.json").string() + " --graphs null_scattering --res 16x16 " +
            "--frames 1 --reference auto --reference-spp 4 --cache " + cache.string() + " --out " + out.string());
        EXPECT_EQ(r.code, 0) << r.output;
        return std::make_pair(r, r.code == 0 ? test::readResults(out) : nlohmann::json());
    };
    auto [r1, j1] = run("first");
    ASSERT_EQ(r1.code, 0);
    EXPECT_NE(r1.output.find("rendering the reference"), std::string::npos) << r1.output;
    EXPECT_EQ(j1["scenes"][0]["references"][0]["cached"], false);
    EXPECT_EQ(j1["scenes"][0]["references"][0]["spp"], 4);

    auto [r2, j2] = run("second");
    EXPECT_EQ(r2.output.find("rendering the reference"), std::string::npos) << r2.output;
    EXPECT_NE(r2.output.find("from the cache"), std::string::npos) << r2.output;
    EXPECT_EQ(j2["scenes"][0]["references"][0]["cached"], true);
    EXPECT_EQ(j2["scenes"][0]["references"][0]["key"], j1["scenes"][0]["references"][0]["key"]);

    // The scene file changes (its description): a new key, rendered anew.
    scene.replace(scene.find("Small default scene"), 5, "Tiny ");
    writeTextFile(dir / "scene.json", scene);
    auto [r3, j3] = run("third");
    EXPECT_NE(r3.output.find("rendering the reference"), std::string::npos) << r3.output;
    EXPECT_EQ(j3["scenes"][0]["references"][0]["cached"], false);
    EXPECT_NE(j3["scenes"][0]["references"][0]["key"], j1["scenes"][0]["references"][0]["key"]);

    // An asset the scene reads changes (the glTF's asset.generator string): rendered anew too.
    const size_t at = gltf.find("\"asset\"");
    ASSERT_NE(at, std::string::npos) << gltf.substr(0, 200);
    gltf.insert(gltf.find('{', at) + 1, "\"extras\": {\"edited\": true}, ");
    writeTextFile(dir / "ground.gltf", gltf);
    auto [r4, j4] = run("fourth");
    EXPECT_NE(r4.output.find("rendering the reference"), std::string::npos) << r4.output;
    EXPECT_NE(j4["scenes"][0]["references"][0]["key"], j3["scenes"][0]["references"][0]["key"]);
}
