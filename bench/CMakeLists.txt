# Benchmark programs: built by default, never run by CI. Each prints its figures; ratios are measured side by
# side in one run. Each area adds a guarded block.

# GPU layer: pipeline creation with and without the SPIR-V optimizer, and from a warm cache.
add_executable(bench-pipeline BenchPipeline.cpp)
target_link_libraries(bench-pipeline PRIVATE ghost_gpu ghost_warnings)

# Render graph: compile time and per-frame CPU cost of a 10-pass plan.
add_executable(bench-graph BenchGraph.cpp)
target_link_libraries(bench-graph PRIVATE ghost_passes ghost_graph ghost_warnings)

# Scene loading: VDB read, NanoVDB conversion, majorant build, glTF load, BVH build, CPU rays per second.
if(TARGET ghost_scene)
  add_executable(ghost-bench-scene SceneBench.cpp)
  target_link_libraries(ghost-bench-scene PRIVATE ghost_scene ghost_core ghost_warnings)
  add_dependencies(ghost-bench-scene ghost-scene-assets)
endif()

# Scenes on the GPU: upload time per asset, GPU closest-hit rays per second through the BVH.
if(TARGET ghost_scene_gpu)
  add_executable(ghost-bench-scene-gpu SceneGpuBench.cpp)
  target_link_libraries(ghost-bench-scene-gpu PRIVATE ghost_scene_gpu ghost_warnings)
  add_dependencies(ghost-bench-scene-gpu ghost-scene-assets)
endif()

# Baseline volume primitives: density pyramid build time and T*/T~/T cost per ray; cloud 128^3 vs 512^3.
if(TARGET ghost_scene_gpu)
  add_executable(ghost-bench-density-pyramid DensityPyramidBench.cpp)
  target_link_libraries(ghost-bench-density-pyramid PRIVATE ghost_scene_gpu ghost_warnings)
  add_dependencies(ghost-bench-density-pyramid ghost-scene-assets)
endif()

# Null-Scattering path tracer: ms per frame and paths per second per shipped scene at 256x256; cloud 128^3 vs 512^3.
if(TARGET ghost_passes AND TARGET ghost_scene_gpu)
  add_executable(ghost-bench-pathtracer PathTracerBench.cpp)
  target_link_libraries(ghost-bench-pathtracer PRIVATE ghost_passes ghost_scene_gpu ghost_warnings)
  add_dependencies(ghost-bench-pathtracer ghost-scene-assets)
endif()

# The three methods' per-pass GPU time side by side (Ghost / Baseline per scene, cloud 512^3 / 128^3 per method).
if(TARGET ghost_compare)
  add_executable(ghost-bench-restir ReSTIRBench.cpp)
  target_link_libraries(ghost-bench-restir PRIVATE ghost_compare ghost_warnings)
  add_dependencies(ghost-bench-restir ghost-scene-assets)
endif()

# Cold start: time to the first frame of the main job's graphs with empty Mesa, SPIR-V and pipeline caches, and warm.
if(TARGET ghost_passes AND TARGET ghost_scene_gpu)
  add_executable(ghost-bench-cold-start ColdStartBench.cpp)
  target_link_libraries(ghost-bench-cold-start PRIVATE ghost_passes ghost_scene_gpu ghost_warnings)
  add_dependencies(ghost-bench-cold-start ghost-scene-assets)
endif()
