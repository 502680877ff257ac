# test_pathtracer: the Null-Scattering path tracer (passes/PathTracer), the ReSTIR passes (Ghost and Baseline) and
# the tracking library they use, proven against analytic and numerically integrated answers and against each other
# on small procedural scenes (VDB grids and glTF written into a temporary folder), plus sweeps over the shipped
# scenes. Fixed seeds; each test states its tolerance.
find_package(OpenVDB REQUIRED)
add_executable(test_pathtracer
  GBufferTest.cpp
  PathTracerTest.cpp
  PathTracerScenes.cpp
  TrackingTest.cpp
  GhostReSTIRTest.cpp
  BaselineTest.cpp
  GraphSweepTest.cpp
  SceneKindTest.cpp
  ${CMAKE_SOURCE_DIR}/scenes/generator/GltfWriter.cpp
)
target_include_directories(test_pathtracer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/scenes/generator)
target_link_libraries(test_pathtracer PRIVATE ghost_test_support ghost_passes ghost_scene_gpu ghost_warnings
  OpenVDB::openvdb GTest::gtest_main)
add_dependencies(test_pathtracer ghost-scene-assets)
gtest_discover_tests(test_pathtracer DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gpu)
