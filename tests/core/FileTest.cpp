// FileTest: every output is published whole (writeFileAtomic): a writer that fails or is killed midway leaves the
// earlier file as it was and no half-written file under the name; unwritable paths are errors that name them.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <fstream>

#include "ErrorOf.h"
#include "core/Error.h"
#include "core/File.h"
#include "core/Image.h"

using namespace ghost;
namespace fs = std::filesystem;
using test::errorOf;

namespace {

fs::path freshDir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("ghost_file_test_" + std::to_string(::getpid())) / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

std::vector<std::string> namesIn(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

Image noise(uint32_t size) {
    Image img(size, size);
    uint32_t state = 12345;
    for (float& v : img.rgba) v = float((state = state * 1664525u + 1013904223u) >> 8) / float(1 << 24);
    return img;
}

// Runs `write` in a child process limited to files of `limit` bytes (RLIMIT_FSIZE): the kernel kills it with
// SIGXFSZ in the middle of writing a larger file, as a kill or a full disk would stop it.
void writeKilledMidway(const std::function<void()>& write, rlim_t limit) {
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        rlimit rl{limit, limit};
        setrlimit(RLIMIT_FSIZE, &rl);
        try {
            write();
        } catch (...) {
            _exit(3);
        }
        _exit(0);
    }
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGXFSZ) << "status " << status;
}

}  // namespace

TEST(File, AtomicWriteReplacesTheFileWholeAndLeavesNoTemporary) {
    const fs::path dir = freshDir("replace");
    writeTextFile(dir / "a.txt", "first\n");
    writeTextFile(dir / "a.txt", "second, longer\n");
    EXPECT_EQ(readTextFile(dir / "a.txt"), "second, longer\n");
    writeTextFile(dir / "sub" / "b.txt", "made its folder\n");
    EXPECT_EQ(namesIn(dir), (std::vector<std::string>{"a.txt", "sub"}));
    EXPECT_EQ(namesIn(dir / "sub"), (std::vector<std::string>{"b.txt"}));
    // A symbolic link keeps pointing at its target, whose content is replaced.
    fs::create_symlink(dir / "a.txt", dir / "link.txt");
    writeTextFile(dir / "link.txt", "through the link\n");
    EXPECT_TRUE(fs::is_symlink(dir / "link.txt"));
    EXPECT_EQ(readTextFile(dir / "a.txt"), "through the link\n");
    // A device is written in place, not replaced.
    writeTextFile("/dev/null", "discarded\n");
    EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

TEST(File, WriterThatFailsLeavesTheOldFileAndNoTemporary) {
    const fs::path dir = freshDir("failing");
    writeTextFile(dir / "out.bin", "the good one\n");
    const std::string e = errorOf([&] {
        writeFileAtomic(dir / "out.bin", [&](const fs::path& tmp) {
            std::ofstream(tmp) << "half of it";
            fail("stopped midway");
        });
    });
    EXPECT_EQ(e, "stopped midway");
    EXPECT_EQ(readTextFile(dir / "out.bin"), "the good one\n");
    EXPECT_EQ(namesIn(dir), (std::vector<std::string>{"out.bin"}));
}

TEST(File, WriterKilledMidwayLeavesTheOldFile) {
    // Before: writeExr, writePng and writeTextFile wrote in place, so this left a cut file under the old name.
    const fs::path dir = freshDir("killed");
    const Image good = noise(32), other = noise(64);
    writeExr(dir / "out.exr", good);
    writePng(dir / "out.png", good);
    const std::string text(200000, 'x');
    writeTextFile(dir / "out.json", "{\"good\": true}\n");
    const auto exrBytes = readBinaryFile(dir / "out.exr"), pngBytes = readBinaryFile(dir / "out.png");
    writeKilledMidway([&] { writeExr(dir / "out.exr", other); }, 4096);
    writeKilledMidway([&] { writePng(dir / "out.png", other); }, 4096);
    writeKilledMidway([&] { writeTextFile(dir / "out.json", text); }, 4096);
    EXPECT_EQ(readBinaryFile(dir / "out.exr"), exrBytes);
    EXPECT_EQ(readBinaryFile(dir / "out.png"), pngBytes);
    EXPECT_EQ(readTextFile(dir / "out.json"), "{\"good\": true}\n");
    EXPECT_EQ(readExr(dir / "out.exr").rgba, good.rgba);
}

TEST(File, UnwritablePathsAreErrorsNamingThem) {
    const fs::path dir = freshDir("unwritable");
    writeTextFile(dir / "regular", "a file, not a folder\n");
    const fs::path under = dir / "regular" / "shot.png";
    EXPECT_NE(errorOf([&] { writePng(under, noise(4)); }).find(under.parent_path().string()), std::string::npos);
    EXPECT_NE(errorOf([&] { checkWritable(under, "option --screenshot"); }).find("option --screenshot: "),
              std::string::npos);
    EXPECT_NE(errorOf([&] { checkWritable("/proc/x/shot.png", "option --screenshot"); }).find("/proc/x"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { checkWritable(dir, "option --out"); }).find("it is a folder"), std::string::npos);
    EXPECT_EQ(errorOf([&] { checkWritable(dir / "new" / "shot.png", "option --screenshot"); }), "");
    EXPECT_FALSE(fs::exists(dir / "new")) << "the check leaves nothing behind, not even the folder";
}
