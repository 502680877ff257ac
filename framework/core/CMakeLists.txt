add_library(ghost_core STATIC
  Cli.cpp
  Error.cpp
  File.cpp
  FileWatcher.cpp
  Image.cpp
  JsonReader.cpp
  Log.cpp
  Profiler.cpp
  Properties.cpp
  PropertyList.cpp
  PropertyOverride.cpp
)
target_include_directories(ghost_core PUBLIC ${CMAKE_SOURCE_DIR}/framework)
target_compile_definitions(ghost_core PUBLIC
  GHOST_SOURCE_DIR="${GHOST_SOURCE_DIR}"
  GHOST_SHADER_CACHE_DIR="${GHOST_SHADER_CACHE_DIR}"
  GHOST_SHARED_DIR="${GHOST_SHARED_DIR}")
target_link_libraries(ghost_core
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE ghost_warnings OpenEXR::OpenEXR PNG::PNG)
