add_library(ghost_gpu STATIC
  CommandList.cpp
  ComputePipeline.cpp
  Device.cpp
  Formats.cpp
  GpuTimer.cpp
  Reflection.cpp
  Resources.cpp
  ShaderCompiler.cpp
  ShaderVars.cpp
)
target_link_libraries(ghost_gpu
  PUBLIC ghost_core Vulkan::Vulkan
  PRIVATE ghost_warnings glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits SPIRV-Tools-opt
          SPIRV-Tools-static Threads::Threads)
