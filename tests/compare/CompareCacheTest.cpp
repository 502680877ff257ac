// The reference cache under concurrent use, kills and damage: two ghost-compare runs that render one entry at the
// same time (a forced interleaving: GHOST_PAUSE_BEFORE_PUBLISH, core/File.h, holds the first run between writing
// its temporaries and renaming them) both succeed and leave a whole entry; a run killed while publishing leaves no
// entry that looks valid; truncated and bit-flipped .json and .exr files are reported with their path, ignored and
// rendered anew.
#include <gtest/gtest.h>

#include <algorithm>

#include "CompareRun.h"
#include "GpuTestEnv.h"
#include "core/File.h"

using namespace ghost;
namespace fs = std::filesystem;

namespace {

std::string cachedRun(const fs::path& cache) {
    return std::string(GHOST_COMPARE_BIN) + " --scene " + test::defaultScene() +
           " --graphs null_scattering --res 16x16 --frames 1 --equal-frames --reference auto --reference-spp 4 --cache " +
           cache.string();
}

// Runs a bash script (written beside its logs) and returns its output.
test::ProgramResult runScript(const fs::path& dir, const std::string& name, const std::string& body) {
    const fs::path script = dir / (name + ".sh");
    writeTextFile(script, "set -u\ncd " + dir.string() + "\n" + body);
    return test::runProgram("bash", script.string());
}

// Shell lines that start `run --out OUT` in the background (its pid in $A, its output in OUT.log), every write into
// `cache` held `ms` milliseconds before its rename, and wait (up to 120 s) until it has reached `pauses` of them.
std::string startPausedRun(const std::string& run, const fs::path& cache, int ms, const std::string& out, int pauses) {
    const std::string log = out + ".log";
    return "rm -f " + log + "\nGHOST_PAUSE_BEFORE_PUBLISH=" + std::to_string(ms) + ":" + cache.string() + "/ " + run +
           " --out " + out + " > " + log + " 2>&1 &\nA=$!\nfor i in $(seq 1200); do [ \"$(grep -c 'pausing before " +
           "publishing' " + log + " 2>/dev/null)\" -ge " + std::to_string(pauses) + " ] && break; sleep 0.1; done\n";
}

// The visible files of a cache folder (temporaries start with a dot).
std::vector<std::string> entryFiles(const fs::path& cache) {
    std::vector<std::string> names;
    if (fs::is_directory(cache))
        for (const auto& e : fs::directory_iterator(cache))
            if (e.path().filename().string()[0] != '.') names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

fs::path onlyEntryWith(const fs::path& cache, const std::string& extension) {
    for (const std::string& name : entryFiles(cache))
        if (fs::path(name).extension() == extension) return cache / name;
    ADD_FAILURE() << "no " << extension << " in " << cache;
    return {};
}

}  // namespace

TEST(ReferenceCache, TwoRunsRenderingOneEntryAtOnceBothSucceed) {
    const fs::path dir = test::tempDir("cache_concurrent"), cache = dir / "cache";
    fs::remove_all(cache);
    // A pauses 15 s before each rename into the cache; B runs whole while A holds its temporaries, then A publishes.
    const std::string run = cachedRun(cache);
    auto r = runScript(dir, "concurrent",
                       startPausedRun(run, cache, 15000, "a", 1) + run +
                           " --out b > b.log 2>&1; echo \"B exit $?\"\nwait $A; echo \"A exit $?\"\n");
    const std::string a = readTextFile(dir / "a.log"), b = readTextFile(dir / "b.log");
    EXPECT_NE(r.output.find("B exit 0"), std::string::npos) << r.output << "\nB:\n" << b;
    EXPECT_NE(r.output.find("A exit 0"), std::string::npos) << r.output << "\nA:\n" << a;
    EXPECT_NE(a.find("pausing before publishing"), std::string::npos) << a;
    EXPECT_NE(a.find("rendering the reference"), std::string::npos) << a;
    EXPECT_NE(b.find("rendering the reference"), std::string::npos) << "B ran while A held its entry\n" << b;
    ASSERT_EQ(entryFiles(cache).size(), 2u);  // <key>.exr and <key>.json
    auto c = test::runProgram(run, "--out " + (dir / "c").string());
    EXPECT_EQ(c.code, 0) << c.output;
    EXPECT_NE(c.output.find("from the cache"), std::string::npos) << c.output;
    EXPECT_EQ(c.output.find("ignoring"), std::string::npos) << c.output;
}

TEST(ReferenceCache, RunKilledWhilePublishingLeavesNoValidLookingEntry) {
    const fs::path dir = test::tempDir("cache_killed"), cache = dir / "cache";
    fs::remove_all(cache);
    const std::string run = cachedRun(cache);
    // Killed in its second pause: the .json is published, the .exr (which makes the entry visible) is not.
    auto r = runScript(dir, "killed",
                       startPausedRun(run, cache, 2000, "k", 2) + "kill -9 $A; wait $A; echo \"killed $?\"\n");
    EXPECT_NE(r.output.find("killed 137"), std::string::npos) << r.output << readTextFile(dir / "k.log");
    for (const std::string& name : entryFiles(cache)) EXPECT_NE(fs::path(name).extension(), ".exr") << name;
    auto next = test::runProgram(run, "--out " + (dir / "next").string());
    EXPECT_EQ(next.code, 0) << next.output;
    EXPECT_NE(next.output.find("rendering the reference"), std::string::npos) << next.output;
    auto last = test::runProgram(run, "--out " + (dir / "last").string());
    EXPECT_EQ(last.code, 0) << last.output;
    EXPECT_NE(last.output.find("from the cache"), std::string::npos) << last.output;
}

TEST(ReferenceCache, TruncatedAndBitFlippedEntriesAreReportedAndRenderedAnew) {
    const fs::path dir = test::tempDir("cache_damaged"), cache = dir / "cache";
    fs::remove_all(cache);
    const std::string run = cachedRun(cache);
    auto first = test::runProgram(run, "--out " + (dir / "first").string());
    ASSERT_EQ(first.code, 0) << first.output;
    const fs::path exr = onlyEntryWith(cache, ".exr"), json = onlyEntryWith(cache, ".json");
    const std::vector<uint8_t> goodExr = readBinaryFile(exr), goodJson = readBinaryFile(json);
    ASSERT_GT(goodJson.size(), 91u);

    const std::string sppField = "\"spp\": ";
    const std::string jsonText(goodJson.begin(), goodJson.end());
    ASSERT_NE(jsonText.find(sppField), std::string::npos) << jsonText;
    struct Damage {
        const char* what;
        fs::path file;
        std::vector<uint8_t> bytes;
    };
    std::vector<Damage> damages;
    damages.push_back({"json truncated to 91 bytes", json, {goodJson.begin(), goodJson.begin() + 91}});
    damages.push_back({"json digit flipped (valid JSON)", json, goodJson});
    damages.back().bytes[jsonText.find(sppField) + sppField.size()] ^= 0x01;  // "4" -> "5"
    damages.push_back({"exr truncated to half", exr, {goodExr.begin(), goodExr.begin() + long(goodExr.size() / 2)}});
    damages.push_back({"exr bit flipped", exr, goodExr});
    damages.back().bytes[goodExr.size() * 2 / 3] ^= 0x10;
    for (size_t i = 0; i < damages.size(); ++i) {
        const Damage& d = damages[i];
        SCOPED_TRACE(d.what);
        writeBinaryFileAtomic(exr, goodExr.data(), goodExr.size());
        writeBinaryFileAtomic(json, goodJson.data(), goodJson.size());
        writeBinaryFileAtomic(d.file, d.bytes.data(), d.bytes.size());
        auto r = test::runProgram(run, "--out " + (dir / ("damaged" + std::to_string(i))).string());
        EXPECT_EQ(r.code, 0) << r.output;
        EXPECT_NE(r.output.find("warning: ignoring the reference cache entry"), std::string::npos) << r.output;
        EXPECT_NE(r.output.find("'" + d.file.string() + "'"), std::string::npos) << r.output;
        EXPECT_NE(r.output.find("rendering it anew"), std::string::npos) << r.output;
        EXPECT_NE(r.output.find("rendering the reference"), std::string::npos) << r.output;
    }
    auto again = test::runProgram(run, "--out " + (dir / "again").string());
    EXPECT_EQ(again.code, 0) << again.output;
    EXPECT_NE(again.output.find("from the cache"), std::string::npos) << "the last rendering was stored\n" << again.output;
}

TEST(ReferenceCache, UnwritableCacheIsRefusedBeforeRendering) {
    const fs::path dir = test::tempDir("cache_unwritable");
    writeTextFile(dir / "file", "a regular file\n");
    auto r = test::runProgram(cachedRun(dir / "file" / "cache"), "--out " + (dir / "out").string());
    EXPECT_NE(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("option --cache: "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find((dir / "file" / "cache").string()), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("rendering the reference"), std::string::npos) << "refused before rendering\n" << r.output;
}
