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

# Cycles comparison (issue 13, goal 1): our PathTracer against Blender Cycles on the CPU, same scenes, cores, spp,
# bounces and resolution (bench/cycles/README.md). Not part of `all` and never run by CI: needs Blender, installed
# by bench/cycles/setup.sh. `cmake --build build --target ghost-bench-cycles`; arguments through
# GHOST_BENCH_CYCLES_ARGS (a CMake list), e.g. -DGHOST_BENCH_CYCLES_ARGS="--spp;256".
if(TARGET ghost-render AND TARGET ghost-scene-assets)
  find_program(GHOST_SYSTEM_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(NOT GHOST_SYSTEM_PYTHON3)
    find_program(GHOST_SYSTEM_PYTHON3 NAMES python3)
  endif()
  set(GHOST_BENCH_CYCLES_ARGS "" CACHE STRING "extra arguments of bench/cycles/cycles_bench.py (a CMake list)")
  add_custom_target(ghost-bench-cycles
    COMMAND ${CMAKE_COMMAND} -E env GHOST_SHARED_DIR=${GHOST_SHARED_DIR}
            ${GHOST_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/cycles/cycles_bench.py
            --ghost-render $<TARGET_FILE:ghost-render> --repo ${CMAKE_SOURCE_DIR}
            --generated ${CMAKE_BINARY_DIR}/generated --out ${CMAKE_BINARY_DIR}/bench-cycles
            ${GHOST_BENCH_CYCLES_ARGS}
    DEPENDS ghost-render ghost-scene-assets
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    USES_TERMINAL
    VERBATIM
    COMMENT "Cycles comparison benchmark (needs Blender: bench/cycles/setup.sh)")
endif()
