add_executable(test_core CliTest.cpp ImageTest.cpp PropertyListTest.cpp)
target_link_libraries(test_core PRIVATE ghost_core ghost_warnings GTest::gtest_main)
gtest_discover_tests(test_core DISCOVERY_TIMEOUT 60)
