add_executable(test_gpu DeviceTest.cpp PipelineCacheTest.cpp ShaderTest.cpp DispatchTest.cpp LoopLimitTest.cpp ReadbackTest.cpp TimerTest.cpp)
target_link_libraries(test_gpu PRIVATE ghost_test_support ghost_gpu ghost_warnings GTest::gtest_main)
gtest_discover_tests(test_gpu DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gpu)
