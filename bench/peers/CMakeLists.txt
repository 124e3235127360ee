# Peers: other engines built from our engine::Model, for the cross-check
# (docs/validation.md) and the speed comparisons (docs/performance.md). Each
# is optional and built only when CMake found it; ubot_bench_peers is always
# built and says which are missing.
add_library(ubot_bench_peers peer_engines.cpp)
target_link_libraries(ubot_bench_peers PUBLIC ubot_bench_core)

if(UBOT_HAVE_BULLET)
  add_library(ubot_peers_bullet bullet_model.cpp)
  target_include_directories(ubot_peers_bullet PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
  target_link_libraries(ubot_peers_bullet PUBLIC ubot_engine PkgConfig::BULLET)

  # The cross-check scenarios: our engine against Bullet on the same Model.
  add_library(ubot_crosscheck
    crosscheck_stats.cpp
    crosscheck_kinematics.cpp
    crosscheck_contacts.cpp
    crosscheck_gaits.cpp
  )
  target_link_libraries(ubot_crosscheck PUBLIC ubot_peers_bullet ubot_robots PRIVATE ubot_bench_core)

  target_sources(ubot_bench_peers PRIVATE bullet_episodes.cpp)
  target_link_libraries(ubot_bench_peers PUBLIC ubot_peers_bullet)
  target_compile_definitions(ubot_bench_peers PRIVATE UBOT_HAVE_BULLET)
endif()

if(UBOT_HAVE_MUJOCO)
  add_library(ubot_peers_mujoco mujoco_model.cpp)
  target_include_directories(ubot_peers_mujoco PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
  target_link_libraries(ubot_peers_mujoco PUBLIC ubot_robots mujoco::mujoco)

  target_sources(ubot_bench_peers PRIVATE mujoco_episodes.cpp)
  target_link_libraries(ubot_bench_peers PUBLIC ubot_peers_mujoco)
  target_compile_definitions(ubot_bench_peers PRIVATE UBOT_HAVE_MUJOCO)
endif()
