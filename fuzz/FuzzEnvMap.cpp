// Environment maps: EnvMap::fromFile on the input written as an .exr (OpenEXR read, then the sampling
// distribution), and one evaluation and sample of the result.
#include "FuzzCommon.h"
#include "scene/EnvMap.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    ghost::fuzz::quietLogs();
    const auto path = ghost::fuzz::writeInput(data, size, "input.exr");
    ghost::fuzz::expectErrorOrSuccess([&] {
        ghost::EnvMap env = ghost::EnvMap::fromFile(path, 1.f, 30.f, "fuzz");
        (void)env.eval({0, 1, 0});
        (void)env.sample({0.3f, 0.7f});
    });
    return 0;
}
