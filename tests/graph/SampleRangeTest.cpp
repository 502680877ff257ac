// SampleRangeTest: references split across machines. ghost-render --sample-range A:B writes partial sums that
// ghost-merge combines into exactly what one render of the same frames gives; bad ranges and mixed runs are refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "GpuTestEnv.h"
#include "RunProgram.h"
#include "core/File.h"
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

TEST(SampleRange, MergeOntoOneOfItsInputsIsRefused) {
    fs::path dir = test::tempDir("sample_range_self");
    auto r = render(kRun + " --sample-range 0:2 --out " + (dir / "a").string());
    ASSERT_EQ(r.code, 0) << r.output;
    r = render(kRun + " --sample-range 2:4 --out " + (dir / "b").string());
    ASSERT_EQ(r.code, 0) << r.output;
    const fs::path a = dir / "a" / "Accumulate.output.exr", b = dir / "b" / "Accumulate.output.exr";
    const auto before = readExr(a).rgba;
    // Also through another spelling of the same path.
    for (const fs::path& out : {a, dir / "b" / ".." / "a" / "Accumulate.output.exr"}) {
        auto m = merge(a.string() + " " + b.string() + " --out " + out.string());
        EXPECT_NE(m.code, 0) << m.output;
        EXPECT_NE(m.output.find("is one of the partials to merge"), std::string::npos) << m.output;
    }
    EXPECT_EQ(readExr(a).rgba, before) << "the partial's sum is intact";
    EXPECT_EQ(readExrAttributes(a).at("ghost.partial"), "sum");
}

TEST(SampleRange, RangesPastTheSamplersIndexAreRefused) {
    // frame * spp + path is a 32-bit index: at 2 paths per frame, frames from 2^31 on would repeat earlier ones.
    fs::path dir = test::tempDir("sample_range_limit");
    auto r = render(kRun + " --sample-range 0:4000000000 --out " + dir.string());
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.output.find("option --sample-range: '0:4000000000': frames up to 4000000000 at PathTracer.spp = 2"),
              std::string::npos) << r.output;
    EXPECT_NE(r.output.find("addresses frames below 2147483648 (2^32 / 2)"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("frame 1/"), std::string::npos) << "refused before rendering\n" << r.output;
    r = render(kRun + " --sample-range 2147483647:2147483648 --out " + (dir / "last").string());
    EXPECT_EQ(r.code, 0) << "the last addressable frame renders\n" << r.output;
}

TEST(SampleRange, KilledWhileWritingLeavesTheEarlierOutputsWhole) {
    // ulimit -f stops ghost-render (SIGXFSZ) in the middle of writing its first output, as a kill would. Before,
    // outputs were written in place: the earlier good EXR was cut to a file whose header still looked valid.
    fs::path dir = test::tempDir("sample_range_killed");
    const std::string args = kRun + " --frames 2 --res 64x64 --out " + (dir / "out").string();
    auto good = render(args);
    ASSERT_EQ(good.code, 0) << good.output;
    std::map<std::string, std::vector<uint8_t>> before;
    for (const auto& e : fs::directory_iterator(dir / "out")) before[e.path().filename().string()] = readBinaryFile(e.path());
    ASSERT_FALSE(before.empty());
    auto killed = test::runProgram("bash", "-c 'ulimit -f 8; exec " + std::string(GHOST_RENDER_BIN) + " " + args +
                                               " --seed 99'");
    EXPECT_NE(killed.code, 0) << killed.output;
    for (const auto& [name, bytes] : before) EXPECT_EQ(readBinaryFile(dir / "out" / name), bytes) << name;
    // ghost-merge likewise.
    std::string parts;
    for (const char* range : {"0:1", "1:2"}) {
        const fs::path out = dir / (std::string("part_") + range[0]);
        ASSERT_EQ(render(kRun + " --res 64x64 --sample-range " + range + " --out " + out.string()).code, 0);
        parts += " " + (out / "Accumulate.output.exr").string();
    }
    ASSERT_EQ(merge(parts + " --out " + (dir / "merged.exr").string()).code, 0);
    const auto merged = readBinaryFile(dir / "merged.exr");
    killed = test::runProgram("bash", "-c 'ulimit -f 8; exec " + std::string(GHOST_MERGE_BIN) + parts + " --out " +
                                          (dir / "merged.exr").string() + "'");
    EXPECT_NE(killed.code, 0) << killed.output;
    EXPECT_EQ(readBinaryFile(dir / "merged.exr"), merged);
}
