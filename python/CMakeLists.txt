# The Python module `ghost` (pybind11, Debian's pybind11-dev) over the framework the programs use: built into
# <build>/python/ (PYTHONPATH=build/python), installed by `cmake --install` into Python's site-packages.
# Built for Debian's /usr/bin/python3, where python3-numpy and python3-pytest live.
find_program(GHOST_MODULE_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT GHOST_MODULE_PYTHON3)
  find_program(GHOST_MODULE_PYTHON3 NAMES python3)
endif()
set(Python_EXECUTABLE ${GHOST_MODULE_PYTHON3})
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG)
if(NOT pybind11_FOUND)
  message(WARNING "pybind11 not found (Debian's pybind11-dev: scripts/install-deps.sh): the Python module 'ghost' is not built")
  return()
endif()

pybind11_add_module(ghost_python MODULE GhostModule.cpp ScriptRenderer.cpp ScriptScene.cpp)
set_target_properties(ghost_python PROPERTIES OUTPUT_NAME ghost LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_include_directories(ghost_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/framework/app/generated)
target_link_libraries(ghost_python PRIVATE ghost_compare ghost_app_render ghost_passes ghost_warnings)
add_dependencies(ghost_python ghost_git_commit)

# `cmake --install`: into the interpreter's platform site-packages under the install prefix. Debian's scheme names
# it local/lib/python3.X/dist-packages relative to /usr, the default prefix being /usr/local already: the
# "local/" goes (so the default install lands in /usr/local/lib/python3.X/dist-packages, on Debian's sys.path).
execute_process(COMMAND ${GHOST_MODULE_PYTHON3} -c
                "import sysconfig; p = sysconfig.get_path('platlib', vars={'platbase': '.'}); print(p[6:] if p.startswith('local/') else p)"
                OUTPUT_VARIABLE GHOST_PYTHON_PLATLIB OUTPUT_STRIP_TRAILING_WHITESPACE)
set(GHOST_PYTHON_INSTALL_DIR ${GHOST_PYTHON_PLATLIB} CACHE STRING "Where cmake --install puts the module (relative to the prefix)")
install(TARGETS ghost_python LIBRARY DESTINATION ${GHOST_PYTHON_INSTALL_DIR})

# Tests (pytest, Debian's python3-pytest) and the examples, run by CTest with the module from this build.
if(GHOST_BUILD_TESTS)
  set(GHOST_PYTHON_TEST_ENV PYTHONPATH=${CMAKE_BINARY_DIR}/python GHOST_BUILD_DIR=${CMAKE_BINARY_DIR})
  add_test(NAME python_module COMMAND ${GHOST_MODULE_PYTHON3} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_module PROPERTIES ENVIRONMENT "${GHOST_PYTHON_TEST_ENV}" LABELS python TIMEOUT 900)
  # The examples as a user runs them from the repository root, at small sizes (matplotlib's Agg backend: no display).
  set(GHOST_EXAMPLES
      "render_and_show.py --res 32 32 --frames 2 --out ${CMAKE_BINARY_DIR}/test-artifacts/examples/render_and_show"
      "sweep_spatial.py --res 32 32 --frames 2 --neighbours 1 4 --radii 4 --reference-frames 2 --out ${CMAKE_BINARY_DIR}/test-artifacts/examples/sweep"
      "equal_time.py scenes/default.json 2 32 32")
  foreach(example ${GHOST_EXAMPLES})
    separate_arguments(args UNIX_COMMAND "${example}")
    list(POP_FRONT args script)
    get_filename_component(name ${script} NAME_WE)
    add_test(NAME python_example_${name} COMMAND ${GHOST_MODULE_PYTHON3} ${CMAKE_SOURCE_DIR}/scripts/examples/${script} ${args}
             WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(python_example_${name} PROPERTIES ENVIRONMENT "${GHOST_PYTHON_TEST_ENV};MPLBACKEND=Agg"
                         LABELS "python;examples" TIMEOUT 1200)
  endforeach()
  # Reuse leaves background pixels as Initial alone renders them (README "No new noise where there was none").
  add_test(NAME background_noise_script
           COMMAND ${GHOST_MODULE_PYTHON3} ${CMAKE_SOURCE_DIR}/scripts/background_noise.py --res 24x24 --frames 4 --check
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(background_noise_script PROPERTIES ENVIRONMENT "${GHOST_PYTHON_TEST_ENV}" LABELS python TIMEOUT 900)
endif()
