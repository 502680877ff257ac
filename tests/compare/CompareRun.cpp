#include "CompareRun.h"

#include "GpuTestEnv.h"
#include "core/File.h"
#include "core/Image.h"

namespace ghost::test {

namespace fs = std::filesystem;

ProgramResult runCompare(const std::string& args) {
    return runProgram(GHOST_COMPARE_BIN, args);
}

std::string defaultScene() {
    return std::string(GHOST_SOURCE_DIR) + "/scenes/default.json";
}

fs::path writeGreyReference(const fs::path& dir, uint32_t size, float value) {
    Image ref(size, size, value);
    for (size_t i = 3; i < ref.rgba.size(); i += 4) ref.rgba[i] = 1.f;
    const fs::path file = dir / ("grey" + std::to_string(size) + ".exr");
    writeExr(file, ref);
    return file;
}

ProgramResult runTinyComparison(const fs::path& dir, const std::string& extra) {
    const fs::path ref = writeGreyReference(dir, 16, 0.25f);
    return runCompare("--scene " + defaultScene() + " --graphs null_scattering --res 16x16 --frames 2 " +
                      "--equal-frames --reference " + ref.string() + " --out " + (dir / "out").string() + " " + extra);
}

nlohmann::json readResults(const fs::path& out) {
    return nlohmann::json::parse(readTextFile(out / "results.json"));
}

}  // namespace ghost::test
