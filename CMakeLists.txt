cmake_minimum_required(VERSION 3.20)
project(GhostReSTIR VERSION 0.1 LANGUAGES C CXX)

option(GHOST_BUILD_TESTS "Build the GoogleTest suites" ON)
option(GHOST_BUILD_EDITOR "Build the GLFW + ImGui editor" ON)
option(GHOST_BUILD_BENCHMARKS "Build the benchmark programs (not run by CI)" ON)
option(GHOST_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(GHOST_BUILD_PYTHON "Build the Python module 'ghost' (pybind11) into <build>/python" ON)
option(GHOST_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang only; never built by CI)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The static libraries are linked into the Python module (a shared object) too.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Debian's OpenVDB ships its Find module here; its glslang config needs Threads found first.
list(APPEND CMAKE_MODULE_PATH /usr/lib/x86_64-linux-gnu/cmake/OpenVDB)
find_package(Threads REQUIRED)
find_package(Vulkan REQUIRED)
find_package(glslang CONFIG REQUIRED)
find_package(SPIRV-Tools-opt CONFIG REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(PNG REQUIRED)

# Warnings for our own targets only (third-party headers are included as SYSTEM where they are noisy).
add_library(ghost_warnings INTERFACE)
target_compile_options(ghost_warnings INTERFACE -Wall -Wextra -Wno-missing-field-initializers)
if(GHOST_SANITIZE)
  target_compile_options(ghost_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(ghost_warnings INTERFACE -fsanitize=address,undefined)
endif()

# Fuzzing (fuzz/, scripts/run-fuzzers.sh): everything in this build is sanitized and instrumented for libFuzzer's
# coverage, so the loaders in the libraries the fuzz targets link are what the fuzzer explores.
if(GHOST_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GHOST_BUILD_FUZZERS needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
                      -fsanitize-ignorelist=${CMAKE_SOURCE_DIR}/fuzz/sanitizer-ignorelist.txt)
  add_link_options(-fsanitize=address,undefined)
endif()

# Where the programs find shaders/, passes/, graphs/ and scenes/ at run time, and where the SPIR-V cache lives.
set(GHOST_SOURCE_DIR ${CMAKE_SOURCE_DIR})
set(GHOST_SHADER_CACHE_DIR ${CMAKE_BINARY_DIR}/shader-cache)
set(GHOST_SHARED_DIR ${CMAKE_SOURCE_DIR}/../shared CACHE PATH "The shared/ folder with the real assets")

add_subdirectory(framework/core)
set(GHOST_SKIP_MODULES "" CACHE STRING "Framework modules to leave out of the build (development aid)")
foreach(module gpu graph scene app)
  if(NOT module IN_LIST GHOST_SKIP_MODULES AND EXISTS ${CMAKE_SOURCE_DIR}/framework/${module}/CMakeLists.txt)
    add_subdirectory(framework/${module})
  endif()
endforeach()
if(EXISTS ${CMAKE_SOURCE_DIR}/passes/CMakeLists.txt)
  add_subdirectory(passes)
endif()

if(GHOST_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(GHOST_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(GHOST_BUILD_BENCHMARKS AND EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
if(GHOST_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
