# The peers' tests: the small version of the Bullet cross-check
# (docs/validation.md) and the MuJoCo peer of the benchmarks
# (docs/performance.md), each configured only when CMake found its peer.
# Cases named Long* run only with -DUBOT_LONG_TESTS=ON.
include(GoogleTest)
set(UBOT_PEER_TESTS "")
if(UBOT_HAVE_BULLET)
  add_executable(test_crosscheck test_crosscheck.cpp)
  target_link_libraries(test_crosscheck PRIVATE ubot_validation GTest::gtest_main)
  add_dependencies(test_crosscheck ubot)  # the report test runs the command
  list(APPEND UBOT_PEER_TESTS test_crosscheck)
  add_executable(test_spread test_spread.cpp)
  target_link_libraries(test_spread PRIVATE ubot_validation GTest::gtest_main)
  target_compile_definitions(test_spread PRIVATE UBOT_HAVE_MUJOCO=$<BOOL:${UBOT_HAVE_MUJOCO}>)
  add_dependencies(test_spread ubot)  # the command's test runs it
  list(APPEND UBOT_PEER_TESTS test_spread)
endif()
if(UBOT_HAVE_MUJOCO)
  add_executable(test_mujoco_peer test_mujoco_peer.cpp)
  target_link_libraries(test_mujoco_peer PRIVATE ubot_peer_mujoco GTest::gtest_main)
  list(APPEND UBOT_PEER_TESTS test_mujoco_peer)
endif()
# --engine mujoco|bullet: the real peers where built, their errors where not.
add_executable(test_reference_engines_cli test_reference_engines_cli.cpp)
target_link_libraries(test_reference_engines_cli PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
add_dependencies(test_reference_engines_cli ubot)
target_compile_definitions(test_reference_engines_cli PRIVATE UBOT_HAVE_MUJOCO=$<BOOL:${UBOT_HAVE_MUJOCO}>
                                                              UBOT_HAVE_BULLET=$<BOOL:${UBOT_HAVE_BULLET}>)
list(APPEND UBOT_PEER_TESTS test_reference_engines_cli)
foreach(name IN LISTS UBOT_PEER_TESTS)
  target_compile_definitions(${name} PRIVATE UBOT_BINARY_DIR="${CMAKE_BINARY_DIR}")
  if(UBOT_LONG_TESTS)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  else()
    gtest_discover_tests(${name} TEST_FILTER "-Long*:*.Long*" DISCOVERY_TIMEOUT 60)
  endif()
endforeach()
