// GraphFile: render graphs as JSON files in graphs/.
//   {
//     "name": "null_scattering",
//     "description": "one line for the editor and --list",
//     "passes": [{"name": "PT", "type": "PathTracer", "properties": {"spp": 1}}, ...],
//     "edges": [{"from": "GBuffer.posW", "to": "PT.posW"}, {"from": "A", "to": "B"},
//               {"from": "Spatial.reservoirs", "to": "Temporal.prevReservoirs", "history": true}],
//     "outputs": ["ToneMapper.output", ...]            // the first one is the display output
//   }
// Unknown keys and values of the wrong type are errors naming the file and the key path (core/JsonReader). save() writes the same
// layout (two-space indent, keys sorted), so load -> save reproduces a file written by save exactly.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "graph/RenderGraph.h"

namespace ghost::graph {

RenderGraph loadGraph(const std::filesystem::path& path);
RenderGraph graphFromJson(const nlohmann::json& json, const std::string& fileLabel);
nlohmann::json graphToJson(const RenderGraph& graph);
std::string graphToText(const RenderGraph& graph);  // what save writes
void saveGraph(const RenderGraph& graph, const std::filesystem::path& path);
// The graph files (*.json) directly in `dir`, e.g. graphs/, sorted by path; none when `dir` is not a directory.
std::vector<std::filesystem::path> graphFilesIn(const std::filesystem::path& dir);

}  // namespace ghost::graph
