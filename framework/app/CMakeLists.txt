# The programs. Each is a thin main over the framework libraries.
add_executable(ghost-info GhostInfo.cpp)
target_link_libraries(ghost-info PRIVATE ghost_gpu ghost_warnings)
