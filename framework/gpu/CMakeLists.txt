add_library(ghost_gpu STATIC
  CommandList.cpp
  ComputePipeline.cpp
  Device.cpp
  Formats.cpp
  GpuTimer.cpp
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
