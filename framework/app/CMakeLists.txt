# The programs. Each is a thin main over the framework libraries.
add_executable(ghost-info GhostInfo.cpp)
target_link_libraries(ghost-info PRIVATE ghost_gpu ghost_warnings)

execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE GHOST_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT GHOST_GIT_COMMIT)
  set(GHOST_GIT_COMMIT "unknown")
endif()

add_executable(ghost-render render/GhostRender.cpp)
target_link_libraries(ghost-render PRIVATE ghost_passes ghost_graph ghost_warnings)
target_compile_definitions(ghost-render PRIVATE GHOST_GIT_COMMIT="${GHOST_GIT_COMMIT}")

# The editor. Its window-free parts (options, camera, GPU scope timer) are a library the
# tests use; the program itself needs GLFW and Dear ImGui (ghost_present, built with GHOST_BUILD_EDITOR).
add_library(ghost_editor_core STATIC
  editor/CameraController.cpp
  editor/EditorOptions.cpp
  editor/ScopeTimer.cpp
)
target_include_directories(ghost_editor_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ghost_editor_core PUBLIC ghost_gpu PRIVATE ghost_warnings)
if(GHOST_BUILD_EDITOR)
  add_executable(ghost-editor
    editor/GhostEditor.cpp
    editor/Editor.cpp
    editor/EditorPanels.cpp
    editor/GraphRenderer.cpp
    editor/ImGuiUi.cpp
  )
  target_link_libraries(ghost-editor PRIVATE ghost_editor_core ghost_present ghost_passes ghost_graph ghost_scene_gpu ghost_warnings)
endif()
