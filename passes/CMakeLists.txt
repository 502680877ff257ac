# Every pass lives in passes/<Pass>/ with its kernels; one library holds them all.
# (GhostReSTIR keeps each method's half of its passes in a folder of its own: */*/*.cpp.)
file(GLOB GHOST_PASS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*/*/*.cpp)
add_library(ghost_passes STATIC PassLibrary.cpp PathSettings.cpp WalkCuts.cpp ${GHOST_PASS_SOURCES})
target_include_directories(ghost_passes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ghost_passes PUBLIC ghost_graph ghost_scene_gpu PRIVATE ghost_warnings)  # SceneDebug binds the scene
