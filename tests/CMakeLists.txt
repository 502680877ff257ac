# Each area has its own test executable; a folder with a CMakeLists.txt is picked up.
# GPU tests run on whatever Vulkan device is present (lavapipe in CI) with validation layers on.
add_subdirectory(support)
foreach(area core gpu graph scene scenegpu volume passes pathtracer app compare)
  if(NOT area IN_LIST GHOST_SKIP_MODULES AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

# The Cycles benchmark's converter (bench/cycles/convert.py): axes, transforms, camera, quads, refusals; and its
# equal-error arithmetic, reference halves, cache key and arguments (test_equal_error.py). Pure Python (stdlib), no
# Blender and no device; the benchmark itself is never run by CI.
find_program(GHOST_TEST_PYTHON3 NAMES python3)
if(GHOST_TEST_PYTHON3)
  add_test(NAME bench_cycles_convert COMMAND ${GHOST_TEST_PYTHON3} ${CMAKE_SOURCE_DIR}/bench/cycles/test_convert.py)
  set_tests_properties(bench_cycles_convert PROPERTIES LABELS bench TIMEOUT 60)
  add_test(NAME bench_cycles_equal_error
           COMMAND ${GHOST_TEST_PYTHON3} ${CMAKE_SOURCE_DIR}/bench/cycles/test_equal_error.py)
  set_tests_properties(bench_cycles_equal_error PROPERTIES LABELS bench TIMEOUT 60)
  # The reuse ablation's arithmetic, tables and graph variants (scripts/reuse_ablation.py), without a device.
  add_test(NAME reuse_ablation_script COMMAND ${GHOST_TEST_PYTHON3} ${CMAKE_SOURCE_DIR}/scripts/test_reuse_ablation.py)
  set_tests_properties(reuse_ablation_script PROPERTIES TIMEOUT 60)
  # The scene files with one kind of motion taken out (scripts/scene_variants.py), and its refusals.
  add_test(NAME scene_variants_script COMMAND ${GHOST_TEST_PYTHON3} ${CMAKE_SOURCE_DIR}/scripts/test_scene_variants.py)
  set_tests_properties(scene_variants_script PROPERTIES TIMEOUT 60)
  # docs/algorithms.md and the code citing it (scripts/check_docs.py): no citation of the old outside document, every
  # cited section exists, every file:function of its paper-term table and every test it names exists.
  add_test(NAME docs_citations
           COMMAND ${GHOST_TEST_PYTHON3} ${CMAKE_SOURCE_DIR}/scripts/check_docs.py ${CMAKE_SOURCE_DIR})
  set_tests_properties(docs_citations PROPERTIES TIMEOUT 60)
  # README's "Pass reference" equals what the passes declare (scripts/pass_docs.py --check runs ghost-render
  # --list-passes --properties, which makes one pass of each type on the device).
  add_test(NAME pass_docs
           COMMAND ${GHOST_TEST_PYTHON3} ${CMAKE_SOURCE_DIR}/scripts/pass_docs.py --check
                   --ghost-render $<TARGET_FILE:ghost-render> --readme ${CMAKE_SOURCE_DIR}/README.md)
  set_tests_properties(pass_docs PROPERTIES TIMEOUT 300)
endif()
