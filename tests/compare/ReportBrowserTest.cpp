// report.html in a real browser (Debian's chromium, headless): the page loads without console errors, every
// image is present, and the flipper's key handler changes the shown image (1 -> 2 -> R -> 1). A screenshot is
// kept in <build>/test-artifacts/report.png.
#include <gtest/gtest.h>

#include <regex>

#include "CompareRun.h"
#include "GpuTestEnv.h"
#include "core/File.h"

using namespace ghost;
namespace fs = std::filesystem;

namespace {

std::string attribute(const std::string& dom, const std::string& name) {
    std::smatch m;
    if (!std::regex_search(dom, m, std::regex(name + "=\"([^\"]*)\""))) return "<missing " + name + ">";
    return m[1];
}

std::string chromium(const std::string& args) {
    return "chromium --headless --no-sandbox --disable-gpu --disable-dev-shm-usage --allow-file-access-from-files " +
           args;
}

}  // namespace

TEST(ReportBrowser, LoadsWithoutErrorsAndTheFlipperSwitchesImages) {
    const fs::path dir = test::tempDir("compare_browser"), out = dir / "out";
    // Two methods, so the flipper has two methods and the reference: the Null-Scattering graph and the
    // reference graph (both measure their linear output).
    auto r = test::runTinyComparison(dir, "--graphs null_scattering,reference");
    ASSERT_EQ(r.code, 0) << r.output;
    const std::string page = "file://" + fs::absolute(out / "report.html").string();

    auto dom = test::runProgram(chromium("--enable-logging=stderr --v=0 --virtual-time-budget=10000 --dump-dom"),
                                "'" + page + "#selftest'");
    ASSERT_EQ(dom.code, 0) << dom.output;
    EXPECT_EQ(attribute(dom.output, "data-selftest-done"), "yes") << dom.output;
    EXPECT_EQ(attribute(dom.output, "data-selftest-errors"), "") << dom.output;
    EXPECT_EQ(attribute(dom.output, "data-selftest-broken"), "") << "images that did not load";
    EXPECT_GE(std::stoi(attribute(dom.output, "data-selftest-images")), 12);
    EXPECT_EQ(attribute(dom.output, "data-selftest-initial"), "default/methods/null_scattering.png");
    EXPECT_EQ(attribute(dom.output, "data-selftest-after2"), "default/methods/reference.png")
        << "key 2: the second method";
    EXPECT_EQ(attribute(dom.output, "data-selftest-after-r"), "default/reference.png") << "key R: the reference image";
    EXPECT_EQ(attribute(dom.output, "data-selftest-after1"), "default/methods/null_scattering.png");
    // Console errors (uncaught exceptions, failed loads) appear in Chromium's log as CONSOLE lines.
    EXPECT_EQ(dom.output.find("Uncaught"), std::string::npos) << dom.output;
    EXPECT_EQ(dom.output.find("ERR_FILE_NOT_FOUND"), std::string::npos) << dom.output;

    ensureDirectory(GHOST_TEST_ARTIFACTS);
    const fs::path shot = fs::path(GHOST_TEST_ARTIFACTS) / "report.png";
    fs::remove(shot);
    auto s = test::runProgram(chromium("--window-size=1280,1800 --hide-scrollbars --screenshot=" + shot.string()),
                              "'" + page + "'");
    ASSERT_EQ(s.code, 0) << s.output;
    EXPECT_GT(fs::file_size(shot), 10000u) << s.output;
}
