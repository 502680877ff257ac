# Shared by every GPU test executable: the validated device and the per-test validation check.
add_library(ghost_test_support STATIC GpuTestEnv.cpp RunProgram.cpp)
target_include_directories(ghost_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ghost_test_support PUBLIC ghost_gpu GTest::gtest PRIVATE ghost_warnings)
