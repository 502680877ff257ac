add_executable(test_graph GraphCompilerTest.cpp GraphFileTest.cpp HistoryEdgeTest.cpp HotReloadTest.cpp ProfilerTest.cpp RenderCliTest.cpp
  SampleRangeTest.cpp TestPasses.cpp)
target_link_libraries(test_graph PRIVATE ghost_test_support ghost_passes ghost_graph ghost_warnings GTest::gtest_main)
target_include_directories(test_graph PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_graph PRIVATE GHOST_RENDER_BIN="$<TARGET_FILE:ghost-render>"
                           GHOST_MERGE_BIN="$<TARGET_FILE:ghost-merge>")
add_dependencies(test_graph ghost-render ghost-merge)
gtest_discover_tests(test_graph DISCOVERY_TIMEOUT 60 PROPERTIES LABELS graph)
