# test_scene: CPU tests of framework/scene against the shared assets (read from GHOST_SHARED_DIR) and the
# procedural assets of ghost-scene-gen (built first, into this build tree's generated/ folder).
find_package(OpenVDB REQUIRED)
add_executable(test_scene
  BlackbodyTest.cpp
  BvhTest.cpp
  CameraTest.cpp
  EnvMapTest.cpp
  LightsTest.cpp
  MajorantGridTest.cpp
  MeshTest.cpp
  MeshoptTest.cpp
  SceneFileTest.cpp
  SceneTest.cpp
  VdbAssetTest.cpp
  VdbErrorTest.cpp
  VolumeSequenceTest.cpp
)
target_include_directories(test_scene PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/tests/support)
find_package(meshoptimizer CONFIG REQUIRED)
target_link_libraries(test_scene PRIVATE ghost_scene ghost_core ghost_warnings OpenVDB::openvdb meshoptimizer::meshoptimizer
  GTest::gtest_main)
add_dependencies(test_scene ghost-scene-assets)
gtest_discover_tests(test_scene DISCOVERY_TIMEOUT 60)
