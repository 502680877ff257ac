add_library(ghost_gpu STATIC
  CommandList.cpp
  ComputePipeline.cpp
  Device.cpp
  Formats.cpp
  GpuReadback.cpp
  GpuTimer.cpp
  PipelineBatch.cpp
  PipelineCache.cpp
  ImageReadback.cpp
  Reflection.cpp
  Resources.cpp
  ShaderCompiler.cpp
  ShaderVars.cpp
)
target_link_libraries(ghost_gpu
  PUBLIC ghost_core Vulkan::Vulkan
  PRIVATE ghost_warnings OpenEXR::OpenEXR glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits SPIRV-Tools-opt
          SPIRV-Tools-static Threads::Threads)
# NanoVDB's GLSL header (nanovdb/PNanoVDB.h, from Debian's libopenvdb-dev) becomes a default shader search path.
find_path(GHOST_NANOVDB_INCLUDE_DIR NAMES nanovdb/PNanoVDB.h DOC "folder holding nanovdb/PNanoVDB.h (for shaders)")
if(GHOST_NANOVDB_INCLUDE_DIR)
  target_compile_definitions(ghost_gpu PRIVATE GHOST_SHADER_EXTRA_INCLUDE_DIR="${GHOST_NANOVDB_INCLUDE_DIR}")
else()
  message(WARNING "nanovdb/PNanoVDB.h not found: shaders that read volumes will not compile")
endif()

# Presentation and Dear ImGui (the editor): a separate library so ghost_gpu itself needs no window system.
if(GHOST_BUILD_EDITOR)
  find_package(glfw3 CONFIG REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(GHOST_IMGUI REQUIRED IMPORTED_TARGET GLOBAL imgui)  # Debian's libimgui-dev (1.86, with backends); pulls in stb
  add_library(ghost_present STATIC Presenter.cpp ImGuiRenderer.cpp)
  target_link_libraries(ghost_present
    PUBLIC ghost_gpu glfw PkgConfig::GHOST_IMGUI
    PRIVATE ghost_warnings)
endif()
