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
