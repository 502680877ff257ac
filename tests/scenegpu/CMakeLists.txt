# test_scenegpu: the scene on the GPU (SceneGpu and the GLSL library in shaders/) against the CPU scene code, on
# the shared assets and the generated ones; and ghost-render's SceneDebug images end to end. Validation on.
add_executable(test_scenegpu
  BvhGpuTest.cpp
  CameraLightsGpuTest.cpp
  EnvMapGpuTest.cpp
  MajorantDdaGpuTest.cpp
  NanoVdbGpuTest.cpp
  RngGpuTest.cpp
  SceneDebugRenderTest.cpp
)
target_include_directories(test_scenegpu PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_scenegpu PRIVATE ghost_test_support ghost_scene_gpu ghost_warnings GTest::gtest_main)
target_compile_definitions(test_scenegpu PRIVATE GHOST_RENDER_BIN="$<TARGET_FILE:ghost-render>")
add_dependencies(test_scenegpu ghost-scene-assets ghost-render)
gtest_discover_tests(test_scenegpu DISCOVERY_TIMEOUT 60 PROPERTIES LABELS scenegpu)
