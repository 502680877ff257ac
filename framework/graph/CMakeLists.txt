add_library(ghost_graph STATIC
  ExecutionPlan.cpp
  GraphCompiler.cpp
  GraphFile.cpp
  GraphRunner.cpp
  PassReference.cpp
  PassRegistry.cpp
  RenderGraph.cpp
  RenderPass.cpp
  RenderPassReflection.cpp
)
target_link_libraries(ghost_graph PUBLIC ghost_gpu ghost_core PRIVATE ghost_warnings)
