// Graph files: loadGraph on the input written to a .json file, then the graph written back out (graphToText), as
// the editor's save does.
#include "FuzzCommon.h"
#include "graph/GraphFile.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    ghost::fuzz::quietLogs();
    const auto path = ghost::fuzz::writeInput(data, size, "graph.json");
    ghost::fuzz::expectErrorOrSuccess([&] {
        ghost::graph::RenderGraph graph = ghost::graph::loadGraph(path);
        (void)ghost::graph::graphToText(graph);
    });
    return 0;
}
