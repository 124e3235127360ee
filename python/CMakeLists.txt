# The Python module `ubot` (docs/python.md): pybind11 bindings that convert
# NumPy arrays and Python values to the libraries' types and back; the logic
# stays in ubot/ and search/. Built as build/python/ubot*.so.
# No link-time optimisation (pybind11's default): the bindings only convert,
# and the libraries they call are built without it.
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
pybind11_add_module(ubot_python MODULE
  module.cpp
  gene_arrays.cpp
  oracle_bindings.cpp
  gait_bindings.cpp
  experiment_bindings.cpp
  coevolve_bindings.cpp
  interruptible.cpp
)
set_target_properties(ubot_python PROPERTIES OUTPUT_NAME ubot LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/python")
target_link_libraries(ubot_python PRIVATE ubot_robots ubot_search ubot_bench_peers TBB::tbb nlohmann_json::nlohmann_json)
target_compile_definitions(ubot_python PRIVATE UBOT_VERSION="${PROJECT_VERSION}")

# A shared object can only take in position-independent code. Without
# semantic interposition the compiler inlines as it does for the executables.
# The peers come along for Oracle(engine="mujoco"|"bullet").
set_target_properties(ubot_engine ubot_engine_blocks_1 ubot_engine_blocks_2 ubot_engine_blocks_3
                      ubot_engine_blocks_4 ubot_engine_blocks_5 ubot_search ubot_robots ubot_bench_core ubot_bench_peers
                      PROPERTIES POSITION_INDEPENDENT_CODE ON)
foreach(peer ubot_peer_mujoco ubot_peer_bullet)
  if(TARGET ${peer})
    set_target_properties(${peer} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()
endforeach()
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  foreach(library ubot_engine ubot_search ubot_robots)
    target_compile_options(${library} PRIVATE -fno-semantic-interposition)
  endforeach()
endif()

# cmake --install BUILD --component python: into the interpreter's
# site-packages unless told otherwise.
execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE ubot_platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
set(UBOT_PYTHON_INSTALL_DIR "${ubot_platlib}" CACHE PATH "Where cmake --install puts the Python module")
install(TARGETS ubot_python LIBRARY DESTINATION "${UBOT_PYTHON_INSTALL_DIR}" COMPONENT python)

# The tests (pytest) run the module from the build folder and the `ubot`
# command line beside it; the example's test needs Debian's python3-cmaes.
set(ubot_python_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "PYTHONDONTWRITEBYTECODE=1" "UBOT_CLI=$<TARGET_FILE:ubot>")
execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import pytest" RESULT_VARIABLE ubot_no_pytest OUTPUT_QUIET ERROR_QUIET)
if(ubot_no_pytest)
  message(STATUS "pytest NOT found (Debian: python3-pytest): the Python tests are not registered")
else()
  add_test(NAME python_tests
           COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}/tests")
  set_tests_properties(python_tests PROPERTIES ENVIRONMENT "${ubot_python_env}" LABELS python)
endif()
execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import cmaes" RESULT_VARIABLE ubot_no_cmaes OUTPUT_QUIET ERROR_QUIET)
if(ubot_no_cmaes)
  message(STATUS "cmaes NOT found (Debian: python3-cmaes): the example python/examples/es_worm8.py is not tested")
else()
  add_test(NAME python_example_es_worm8
           COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/examples/es_worm8.py" --generations 2 --seconds 1)
  set_tests_properties(python_example_es_worm8 PROPERTIES ENVIRONMENT "${ubot_python_env}" LABELS python)
endif()
