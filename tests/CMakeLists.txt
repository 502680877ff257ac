# Each area has its own test executable; a folder with a CMakeLists.txt is picked up.
# GPU tests run on whatever Vulkan device is present (lavapipe in CI) with validation layers on.
add_subdirectory(support)
foreach(area core gpu graph scene scenegpu volume passes pathtracer app compare)
  if(NOT area IN_LIST GHOST_SKIP_MODULES AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
