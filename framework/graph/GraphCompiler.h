// GraphCompiler: turns a RenderGraph into an ExecutionPlan through named stages, each with one job:
//   resolveTypes -> reflect -> validate -> cull -> order -> allocate -> planBarriersAndTimers
// Every error names the graph, the pass and the field, and what was expected.
//
// History edges (RenderGraph::addEdge(from, to, true); "history": true in a graph file) are validated like other
// edges (fields exist, kinds, formats and element sizes agree, one edge per input) and must join an output to an
// input. They are left out of the cycle check and the order, so they may point backwards. The input is bound to
// the copy its source wrote in the previous frame; the source's resource becomes a persistent pair, swapped
// every frame and never aliased. On a frame with invalid history (the first after a compile, resize, reset or
// cut: RenderData::historyValid() false) that copy is zeroed, so kernels can still bind and read it. Culling:
// a pass that runs keeps its history sources running; a history edge into a culled pass keeps nothing alive.
#pragma once

#include <memory>

#include "graph/ExecutionPlan.h"
#include "graph/PassRegistry.h"
#include "graph/RenderGraph.h"

namespace ghost::graph {

struct CompileOptions {
    uint32_t width = 64, height = 64;
    Scene* scene = nullptr;
    const PassRegistry* registry = nullptr;  // nullptr = PassRegistry::global()
};

std::unique_ptr<ExecutionPlan> compileGraph(RenderGraph& graph, gpu::DevicePtr device, const CompileOptions& options);

}  // namespace ghost::graph

namespace ghost::graph {

// Hot reload: rebuilds every pass instance from its current properties, which recompiles its kernels (unchanged
// files are cache hits). A pass whose rebuild fails keeps its old instance, so the last good program keeps
// running; the failures are returned ("pass 'X': shader '...' failed to compile: file:line: message"), empty when
// all succeeded. The caller must make sure the GPU no longer uses the old instances (device idle).
std::string reloadPasses(RenderGraph& graph, gpu::DevicePtr device, const PassRegistry* registry = nullptr);

}  // namespace ghost::graph
