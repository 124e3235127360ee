# One GoogleTest executable per tests/test_*.cpp; every case is registered with
# ctest. Long runs are registered only with -DUBOT_LONG_TESTS=ON (their names
# start with Long).
include(GoogleTest)
file(GLOB UBOT_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
# The MJCF export test loads the export with MuJoCo (found in the top-level
# CMakeLists.txt); without MuJoCo that one test is not built.
if(NOT UBOT_HAVE_MUJOCO)
  list(FILTER UBOT_TEST_SOURCES EXCLUDE REGEX "/test_export_mujoco\\.cpp$")
endif()
# The browser test needs headless Chromium (Debian: chromium-headless-shell or
# chromium) and libpng to read its screenshots.
find_program(UBOT_CHROMIUM NAMES chromium-headless-shell chromium chromium-browser)
find_package(PNG QUIET)
if(NOT UBOT_CHROMIUM OR NOT PNG_FOUND)
  message(STATUS "Chromium or libpng NOT found (Debian: chromium-headless-shell, libpng-dev): "
                 "test_report_browser is not built")
  list(FILTER UBOT_TEST_SOURCES EXCLUDE REGEX "/test_report_browser\\.cpp$")
endif()
# Injects full-disk and read-only faults into a real ubot (test_write_faults).
add_library(ubot_write_faults MODULE fault/write_faults.cpp)
target_link_libraries(ubot_write_faults PRIVATE ${CMAKE_DL_LIBS})
# The URDF check needs urdfdom's check_urdf (Debian: liburdfdom-tools).
find_program(UBOT_CHECK_URDF check_urdf)
if(NOT UBOT_CHECK_URDF)
  message(STATUS "check_urdf NOT found (Debian: liburdfdom-tools): test_export_urdf_check is not built")
  list(FILTER UBOT_TEST_SOURCES EXCLUDE REGEX "/test_export_urdf_check\\.cpp$")
endif()
# The MPI test runs mpirun (tools/CMakeLists.txt finds MPI; Debian: libopenmpi-dev, openmpi-bin).
if(NOT UBOT_HAVE_MPI)
  message(STATUS "MPI NOT found: test_mpi_cli is not built")
  list(FILTER UBOT_TEST_SOURCES EXCLUDE REGEX "/test_mpi_cli\\.cpp$")
endif()
# The "quick" label: the tests of what reads and writes files (the command
# line, experiments, faults, the search) that CI also runs under the address
# and undefined-behaviour sanitizers (tools/test.sh --sanitize ... --quick);
# target quick_tests builds just them.
set(UBOT_QUICK_TESTS test_cli test_evolve_cli test_map_elites_cli test_damaged_files_cli test_write_faults test_divergence_cli
    test_module_file test_configuration test_configuration_cli test_option_ranges_cli
    test_reproduction_grid test_reproduce_cli test_controller_expression_cli)
add_custom_target(quick_tests)
add_dependencies(quick_tests ubot ubot_write_faults)
foreach(src IN LISTS UBOT_TEST_SOURCES)
  get_filename_component(name "${src}" NAME_WE)
  add_executable(${name} "${src}")
  target_link_libraries(${name} PRIVATE ubot_robots ubot_engine fcl PkgConfig::CCD GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE UBOT_BINARY_DIR="${CMAKE_BINARY_DIR}"
                                             UBOT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                             UBOT_DATA_DIR="${UBOT_DATA_DIR}")
  if(name STREQUAL "test_export_mujoco")
    target_link_libraries(${name} PRIVATE mujoco::mujoco)
  endif()
  if(name STREQUAL "test_mpi_cli")
    target_compile_definitions(${name} PRIVATE UBOT_MPIEXEC="${UBOT_MPIEXEC}")
  endif()
  if(name STREQUAL "test_export_urdf_check")
    target_compile_definitions(${name} PRIVATE UBOT_CHECK_URDF="${UBOT_CHECK_URDF}")
  endif()
  if(name STREQUAL "test_write_faults")
    add_dependencies(${name} ubot_write_faults)
    target_compile_definitions(${name} PRIVATE UBOT_WRITE_FAULTS="$<TARGET_FILE:ubot_write_faults>")
  endif()
  if(name STREQUAL "test_report_browser")
    target_link_libraries(${name} PRIVATE PNG::PNG)
    target_compile_definitions(${name} PRIVATE UBOT_CHROMIUM="${UBOT_CHROMIUM}")
  endif()
  if(name STREQUAL "test_bench_cli")  # which peers `ubot bench --peers` must run, and MuJoCo's version
    target_compile_definitions(${name} PRIVATE UBOT_HAVE_MUJOCO=$<BOOL:${UBOT_HAVE_MUJOCO}>
                                               UBOT_HAVE_BULLET=$<BOOL:${UBOT_HAVE_BULLET}>
                                               UBOT_MUJOCO_VERSION="${mujoco_VERSION}")
  endif()
  set(discover DISCOVERY_TIMEOUT 60)
  if(NOT UBOT_LONG_TESTS)
    list(APPEND discover TEST_FILTER "-Long*:*.Long*")
  endif()
  if(name IN_LIST UBOT_QUICK_TESTS)
    list(APPEND discover PROPERTIES LABELS quick)
    add_dependencies(quick_tests ${name})
  endif()
  gtest_discover_tests(${name} ${discover})
endforeach()

if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/search/CMakeLists.txt")
  add_subdirectory(search)
endif()
# The fuzz harnesses; without UBOT_FUZZ, ctest replays their corpus.
add_subdirectory(fuzz)
# The peers' tests (Bullet, MuJoCo), each built only with its peer.
add_subdirectory(peers)
