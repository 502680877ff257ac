# Editor tests: the window-free parts (camera controller, command line) always; the end-to-end run under a
# virtual display (Xvfb) when the editor is built.
add_executable(test_app CameraControllerTest.cpp EditorOptionsTest.cpp)
target_link_libraries(test_app PRIVATE ghost_editor_core ghost_warnings GTest::gtest_main)
gtest_discover_tests(test_app DISCOVERY_TIMEOUT 60)

if(TARGET ghost-editor)
  add_executable(test_editor EditorXvfbTest.cpp)
  target_link_libraries(test_editor PRIVATE ghost_core ghost_warnings PNG::PNG GTest::gtest_main)
  target_compile_definitions(test_editor PRIVATE GHOST_EDITOR_BIN="$<TARGET_FILE:ghost-editor>")
  add_dependencies(test_editor ghost-editor)
  # RUN_SERIAL: the window-latency test measures frame times, which other tests on the same cores would distort.
  gtest_discover_tests(test_editor DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gpu TIMEOUT 300 RUN_SERIAL TRUE)
endif()
