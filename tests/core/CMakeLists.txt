add_executable(test_core CliTest.cpp FileTest.cpp ImageTest.cpp PropertyListTest.cpp)
target_include_directories(test_core PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
target_link_libraries(test_core PRIVATE ghost_core ghost_warnings GTest::gtest_main)
gtest_discover_tests(test_core DISCOVERY_TIMEOUT 60)
