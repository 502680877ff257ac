# ghost_scene: scene files, volumes (OpenVDB -> NanoVDB, majorant grids), glTF meshes, BVH, lights, environment
# maps and cameras, all on the CPU. GPU upload lives with framework/gpu; these structs are laid out for std430.
find_package(OpenVDB REQUIRED)
find_package(meshoptimizer CONFIG REQUIRED)  # EXT_meshopt_compression decoding (Debian: libmeshoptimizer-dev)

add_library(ghost_scene STATIC
  Blackbody.cpp
  BVH.cpp
  Camera.cpp
  DensityPyramidLayout.cpp
  EnvMap.cpp
  Lights.cpp
  MajorantGrid.cpp
  GltfMeshopt.cpp
  Mesh.cpp
  NanoGrid.cpp
  Scene.cpp
  SceneFile.cpp
  TinyGltfImpl.cpp
  VdbFile.cpp
  Volume.cpp
  VolumeSequence.cpp
)
target_include_directories(ghost_scene PUBLIC ${CMAKE_SOURCE_DIR}/framework)
# Where `${GENERATED}` in scene files points by default: this build tree's output of ghost-scene-gen.
set(GHOST_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
target_compile_definitions(ghost_scene PUBLIC GHOST_GENERATED_DIR="${GHOST_GENERATED_DIR}")
# tinygltf is compiled here from its single header (TinyGltfImpl.cpp, configured in TinyGltf.h) without stb:
# only material factors are read, so Debian's libtinygltf.so is not linked.
target_link_libraries(ghost_scene
  PUBLIC ghost_core Threads::Threads
  PRIVATE ghost_warnings OpenVDB::openvdb meshoptimizer::meshoptimizer)

# Procedural assets for the shipped scenes and the tests, written into the build tree (never into git).
add_executable(ghost-scene-gen
  ${CMAKE_SOURCE_DIR}/scenes/generator/SceneGen.cpp
  ${CMAKE_SOURCE_DIR}/scenes/generator/Noise.cpp
  ${CMAKE_SOURCE_DIR}/scenes/generator/GltfWriter.cpp
)
# Only ghost_core and the header-only scene/Math.h: editing the scene library does not regenerate the assets.
target_include_directories(ghost-scene-gen PRIVATE ${CMAKE_SOURCE_DIR}/framework)
target_link_libraries(ghost-scene-gen PRIVATE ghost_core ghost_warnings OpenVDB::openvdb Threads::Threads)
set(GHOST_GENERATED_STAMP ${GHOST_GENERATED_DIR}/.stamp)
add_custom_command(
  OUTPUT ${GHOST_GENERATED_STAMP}
  COMMAND ghost-scene-gen --out ${GHOST_GENERATED_DIR}
  COMMAND ${CMAKE_COMMAND} -E touch ${GHOST_GENERATED_STAMP}
  DEPENDS ghost-scene-gen
  COMMENT "Generating procedural scene assets in ${GHOST_GENERATED_DIR}"
  VERBATIM)
add_custom_target(ghost-scene-assets ALL DEPENDS ${GHOST_GENERATED_STAMP})

# ghost_scene_gpu: the scene on the GPU (SceneGpu: uploads, per-frame updates, binding by name into set 1 of
# shaders/scene/SceneBindings.glsl; DensityPyramid: the Baseline's coarse density grids, set 2, built by the
# kernels beside it). Separate from ghost_scene so the CPU library and its tests need no Vulkan.
if(TARGET ghost_gpu)
  add_library(ghost_scene_gpu STATIC SceneGpu.cpp DensityPyramid.cpp)
  target_link_libraries(ghost_scene_gpu PUBLIC ghost_scene ghost_gpu PRIVATE ghost_warnings)
endif()
