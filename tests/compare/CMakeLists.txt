# ghost-compare: its parts on the CPU (cache keys, crops, equal-time arithmetic), the program end to end on
# lavapipe (bad input, a tiny comparison, the reference cache), and report.html in headless Chromium.
add_executable(test_compare CompareUnitTest.cpp CompareCliTest.cpp CompareCacheTest.cpp CompareRun.cpp)
target_link_libraries(test_compare PRIVATE ghost_compare ghost_test_support ghost_warnings GTest::gtest_main)
target_compile_definitions(test_compare PRIVATE GHOST_COMPARE_BIN="$<TARGET_FILE:ghost-compare>")
add_dependencies(test_compare ghost-compare ghost-scene-assets)
gtest_discover_tests(test_compare DISCOVERY_TIMEOUT 60 PROPERTIES LABELS compare TIMEOUT 900)

# The page in a real browser (Debian's chromium, from scripts/install-deps.sh); label `browser`.
add_executable(test_compare_browser ReportBrowserTest.cpp CompareRun.cpp)
target_link_libraries(test_compare_browser PRIVATE ghost_core ghost_test_support ghost_warnings GTest::gtest_main)
target_compile_definitions(test_compare_browser PRIVATE GHOST_COMPARE_BIN="$<TARGET_FILE:ghost-compare>"
                           GHOST_TEST_ARTIFACTS="${CMAKE_BINARY_DIR}/test-artifacts")
add_dependencies(test_compare_browser ghost-compare ghost-scene-assets)
gtest_discover_tests(test_compare_browser DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "compare;browser" TIMEOUT 900)
