// SampleRangeTest: references split across machines. ghost-render --sample-range A:B writes partial sums that
// ghost-merge combines into exactly what one render of the same frames gives; bad ranges and mixed runs are refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "GpuTestEnv.h"
#include "RunProgram.h"
#include "core/Image.h"

using namespace ghost;
namespace fs = std::filesystem;

namespace {

test::ProgramResult render(const std::string& args) { return test::runProgram(GHOST_RENDER_BIN, args); }
test::ProgramResult merge(const std::string& args) { return test::runProgram(GHOST_MERGE_BIN, args); }

const std::string kSource = GHOST_SOURCE_DIR;
const std::string kRun = "--graph " + kSource + "/graphs/reference.json --scene " + kSource +
                         "/scenes/default.json --res 16x16 --seed 3 --set PathTracer.spp=2";

}  // namespace

TEST(SampleRange, FourPartialsMergeToTheFullRender) {
    fs::path dir = test::tempDir("sample_range");
    auto full = render(kRun + " --frames 8 --time 0 --out " + (dir / "full").string());
    ASSERT_EQ(full.code, 0) << full.output;
    std::string parts;
    for (const char* r : {"4:6", "0:2", "6:8", "2:4"}) {  // rendered and listed out of order
        const fs::path out = dir / (std::string("part_") + r[0]);
        auto p = render(kRun + " --sample-range " + r + " --out " + out.string());
        ASSERT_EQ(p.code, 0) << p.output;
        EXPECT_NE(p.output.find(std::string("(the sum over frames ") + r), std::string::npos) << p.output;
        parts += " " + (out / "Accumulate.output.exr").string();
    }
    auto m = merge(parts + " --out " + (dir / "merged.exr").string());
    ASSERT_EQ(m.code, 0) << m.output;
    EXPECT_NE(m.output.find("the mean of frames 0:8 (8 frames from 4 partials)"), std::string::npos) << m.output;
    const Image a = readExr(dir / "merged.exr"), b = readExr(dir / "full" / "Accumulate.output.exr");
    ASSERT_EQ(a.rgba.size(), b.rgba.size());
    // Bound: the full render's running mean rounds once per frame (8 x 2^-24 relative to the larger of the mean and
    // the sample), the partials' means the same, and scaling and merging add two roundings: well under 2e-6 of a
    // pixel's value, measured against the larger of the pixel and 1% of the image mean (dark pixels of bright
    // samples). The frames themselves are the same random numbers, so nothing statistical is left.
    double mean = 0;
    for (float v : b.rgba) mean += v / double(b.rgba.size());
    double worst = 0;
    for (size_t i = 0; i < a.rgba.size(); ++i)
        worst = std::max(worst, std::abs(double(a.rgba[i]) - b.rgba[i]) / std::max(std::abs(double(b.rgba[i])), 0.01 * mean));
    EXPECT_LT(worst, 2e-6) << "merged vs full render";
    EXPECT_GT(mean, 0.05) << "the scene renders something";
    // The merged file says what it holds, and cannot be merged again.
    EXPECT_EQ(readExrAttributes(dir / "merged.exr").at("ghost.partial"), "mean");
    auto again = merge((dir / "merged.exr").string() + " --out " + (dir / "again.exr").string());
    EXPECT_NE(again.code, 0);
    EXPECT_NE(again.output.find("a merged mean cannot be merged again"), std::string::npos) << again.output;
}

TEST(SampleRange, MissingOverlappingAndMixedRangesAreRefused) {
    fs::path dir = test::tempDir("sample_range_bad");
    auto part = [&](const std::string& range, const std::string& extra, const std::string& name) {
        auto r = render(kRun + extra + " --sample-range " + range + " --out " + (dir / name).string());
        EXPECT_EQ(r.code, 0) << r.output;
        return (dir / name / "Accumulate.output.exr").string();
    };
    const std::string a = part("0:2", "", "a"), b = part("1:3", "", "b"), c = part("4:5", "", "c"),
                      other = part("2:4", " --seed 4", "other");
    auto r = merge(a + " " + c + " --out " + (dir / "m.exr").string());
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.output.find("frames 2:4 are missing between"), std::string::npos) << r.output;
    r = merge(a + " " + b + " --out " + (dir / "m.exr").string());
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.output.find("the ranges overlap"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("(frames 1 .. 1 would count twice)"), std::string::npos) << r.output;
    r = merge(a + " " + other + " --out " + (dir / "m.exr").string());
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.output.find("is from another run than"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "m.exr"));

    // Refused before rendering: bad ranges, --frames beside a range, graphs whose frames are not independent.
    r = render(kRun + " --sample-range 5:3 --out " + dir.string());
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.output.find("option --sample-range: '5:3': expected A < B"), std::string::npos) << r.output;
    r = render(kRun + " --sample-range 2 --out " + dir.string());
    EXPECT_NE(r.output.find("expected A:B, two non-negative integers"), std::string::npos) << r.output;
    r = render(kRun + " --sample-range 0:4 --frames 4 --out " + dir.string());
    EXPECT_NE(r.output.find("option --sample-range sets the frames (4); drop --frames"), std::string::npos) << r.output;
    r = render("--graph " + kSource + "/graphs/ghost_restir.json --scene " + kSource +
               "/scenes/default.json --res 16x16 --sample-range 0:2 --out " + dir.string());
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.output.find("carries history between frames"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("frame 1/"), std::string::npos) << "refused before rendering\n" << r.output;
    r = render("--graph " + kSource + "/graphs/test_pattern.json --res 16x16 --sample-range 0:2 --out " + dir.string());
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.output.find("marks no output of an Accumulate pass"), std::string::npos) << r.output;
}
