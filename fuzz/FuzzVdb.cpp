// VDB files: readVdbFileInfo (the grid list), then loadVdbGrids on the scalar grids it lists (at most four, the
// first also building a majorant) and on one name the file does not have.
#include <vector>

#include "FuzzCommon.h"
#include "scene/VdbFile.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    ghost::fuzz::quietLogs();
    const auto path = ghost::fuzz::writeInput(data, size, "input.vdb");
    std::vector<std::string> names;
    ghost::fuzz::expectErrorOrSuccess([&] {
        const ghost::VdbFileInfo info = ghost::readVdbFileInfo(path);
        for (const auto& g : info.grids)
            if (names.size() < 4) names.push_back(g.name);
    });
    ghost::fuzz::expectErrorOrSuccess([&] {
        ghost::VdbLoadOptions options;
        options.maxGridBytes = uint64_t(64) << 20;
        options.majorantGrid = names.empty() ? "density" : names[0];
        options.context = "fuzz";
        (void)ghost::loadVdbGrids(path, names.empty() ? std::vector<std::string>{"density"} : names, options);
    });
    return 0;
}
