add_executable(test_gpu GpuTestEnv.cpp DeviceTest.cpp ShaderTest.cpp DispatchTest.cpp TimerTest.cpp)
target_link_libraries(test_gpu PRIVATE ghost_gpu ghost_warnings GTest::gtest_main)
target_include_directories(test_gpu PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(test_gpu DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gpu)
