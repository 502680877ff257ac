# The programs. Each is a thin main over the framework libraries.
add_executable(ghost-info GhostInfo.cpp)
target_link_libraries(ghost-info PRIVATE ghost_gpu ghost_warnings)

# GitCommit.h: the commit the programs are built from (GitCommit.cmake runs at every build, rewriting the header
# only when the commit or its "-dirty" mark changes).
set(GHOST_GIT_COMMIT_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/GitCommit.h)
add_custom_target(ghost_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${GHOST_GIT_COMMIT_HEADER}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/GitCommit.cmake
  BYPRODUCTS ${GHOST_GIT_COMMIT_HEADER}
  COMMENT "the commit the programs report")

# What the headless programs share: graph and scene set-up, scene animation, metrics, previews.
add_library(ghost_app_render STATIC common/PartialRender.cpp common/RenderSetup.cpp)
target_link_libraries(ghost_app_render PUBLIC ghost_graph ghost_scene_gpu PRIVATE ghost_warnings)

add_executable(ghost-render render/GhostRender.cpp)
target_link_libraries(ghost-render PRIVATE ghost_app_render ghost_passes ghost_graph ghost_warnings)
target_include_directories(ghost-render PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_dependencies(ghost-render ghost_git_commit)

# ghost-merge: partial renders (ghost-render --sample-range) into one mean.
add_executable(ghost-merge merge/GhostMerge.cpp)
target_link_libraries(ghost-merge PRIVATE ghost_app_render ghost_warnings)

# ghost-compare: methods side by side against a reference, and the report. Its parts are a library the tests use.
add_library(ghost_compare STATIC
  compare/CompareOptions.cpp
  compare/Comparison.cpp
  compare/EqualTime.cpp
  compare/Evaluator.cpp
  compare/GraphRun.cpp
  compare/Plots.cpp
  compare/Reference.cpp
  compare/ReportHtml.cpp
  compare/ReportImages.cpp
  compare/Results.cpp
  compare/RunComparison.cpp
  compare/SceneAssets.cpp
)
target_include_directories(ghost_compare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/compare)
target_link_libraries(ghost_compare PUBLIC ghost_app_render ghost_passes PRIVATE ghost_warnings)
add_executable(ghost-compare compare/GhostCompare.cpp)
target_link_libraries(ghost-compare PRIVATE ghost_compare ghost_warnings)
target_compile_definitions(ghost_compare PRIVATE GHOST_REFERENCE_CACHE_DIR="${CMAKE_BINARY_DIR}/reference-cache")
target_include_directories(ghost-compare PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_dependencies(ghost-compare ghost_git_commit)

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
    editor/EditorRenderThread.cpp
    editor/GraphRenderer.cpp
    editor/ImGuiUi.cpp
  )
  target_link_libraries(ghost-editor PRIVATE ghost_editor_core ghost_present ghost_passes ghost_graph ghost_scene_gpu ghost_warnings)
endif()

# `make render-references` (not in CI): converged references of every shipped scene with graphs/reference.json,
# written to <build>/references/<scene>/ (EXR per output, PNG preview, profile). Long on lavapipe.
set(GHOST_REFERENCE_FRAMES 64 CACHE STRING "Frames accumulated by render-references")
set(GHOST_REFERENCE_RES 256x256 CACHE STRING "Resolution of render-references")
file(GLOB GHOST_SHIPPED_SCENES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/scenes/*.json)
set(GHOST_REFERENCE_COMMANDS)
foreach(scene_file ${GHOST_SHIPPED_SCENES})
  get_filename_component(scene_name ${scene_file} NAME_WE)
  list(APPEND GHOST_REFERENCE_COMMANDS
       COMMAND $<TARGET_FILE:ghost-render> --scene ${scene_file} --graph ${CMAKE_SOURCE_DIR}/graphs/reference.json
               --frames ${GHOST_REFERENCE_FRAMES} --res ${GHOST_REFERENCE_RES} --time 0
               --out ${CMAKE_BINARY_DIR}/references/${scene_name}
               --profile ${CMAKE_BINARY_DIR}/references/${scene_name}/profile.json)
endforeach()
add_custom_target(render-references ${GHOST_REFERENCE_COMMANDS}
                  DEPENDS ghost-render ghost-scene-assets
                  COMMENT "Rendering references of every shipped scene into ${CMAKE_BINARY_DIR}/references"
                  VERBATIM)
