# libFuzzer targets for the file loaders (built only with -DGHOST_BUILD_FUZZERS=ON and clang; see
# scripts/run-fuzzers.sh). Each target feeds its input to one loader: a ghost::Error is the expected answer to bad
# input; a crash, a sanitizer report, an abort or any other exception is a finding.
if(NOT TARGET ghost_scene)
  message(FATAL_ERROR "fuzz/ needs the scene module (leave 'scene' out of GHOST_SKIP_MODULES)")
endif()
find_package(OpenVDB REQUIRED)

function(ghost_add_fuzzer name source)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ghost_warnings ${ARGN})
endfunction()

# The graph loader without the GPU: ghost_graph as a whole links ghost_gpu (passes record Vulkan work), but loading
# a graph file needs only GraphFile.cpp and RenderGraph.cpp, which see Vulkan's headers through RenderPass.h.
add_library(ghost_fuzz_graph_file STATIC
  ${CMAKE_SOURCE_DIR}/framework/graph/GraphFile.cpp
  ${CMAKE_SOURCE_DIR}/framework/graph/RenderGraph.cpp)
target_link_libraries(ghost_fuzz_graph_file PUBLIC ghost_core Vulkan::Headers PRIVATE ghost_warnings)

ghost_add_fuzzer(fuzz_scene_file FuzzSceneFile.cpp ghost_scene)
ghost_add_fuzzer(fuzz_graph_file FuzzGraphFile.cpp ghost_fuzz_graph_file)
ghost_add_fuzzer(fuzz_vdb FuzzVdb.cpp ghost_scene)
ghost_add_fuzzer(fuzz_gltf FuzzGltf.cpp ghost_scene)
ghost_add_fuzzer(fuzz_envmap FuzzEnvMap.cpp ghost_scene)

# Writes small seed inputs (tiny VDBs, glTF/GLB, EXRs in several compressions) into a corpus folder.
add_executable(ghost-fuzz-seeds MakeSeeds.cpp)
find_package(meshoptimizer CONFIG REQUIRED)
target_link_libraries(ghost-fuzz-seeds PRIVATE ghost_core ghost_warnings OpenVDB::openvdb OpenEXR::OpenEXR Threads::Threads
  meshoptimizer::meshoptimizer)

add_custom_target(ghost-fuzzers DEPENDS fuzz_scene_file fuzz_graph_file fuzz_vdb fuzz_gltf fuzz_envmap ghost-fuzz-seeds)
