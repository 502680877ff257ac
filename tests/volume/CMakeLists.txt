# test_volume: the Baseline's volume primitives (framework/scene/DensityPyramid*, shaders/volume/DensityPyramid.glsl,
# ApproxTransmittance.glsl, RegularTracking.glsl) against CPU twins: the pyramid levels bit for bit on procedural
# grids and real assets, the conservative copy's guarantees, T*, T~ and T ray by ray, the distance samples'
# distribution (fixed seeds, stated confidence), history across animated frames, memory limits and truncation
# counts on the shipped scenes. Validation on.
find_package(OpenVDB REQUIRED)
add_executable(test_volume
  ApproxTransmittanceTest.cpp
  DensityPyramidTest.cpp
  PyramidCpu.cpp
  VolumeTestUtil.cpp
)
target_include_directories(test_volume PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/tests/scenegpu)
target_link_libraries(test_volume PRIVATE ghost_test_support ghost_scene_gpu ghost_warnings OpenVDB::openvdb
  GTest::gtest_main)
# The CPU twins must round like the kernels: no fused multiply-add.
target_compile_options(test_volume PRIVATE -ffp-contract=off)
add_dependencies(test_volume ghost-scene-assets)
gtest_discover_tests(test_volume DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gpu)
