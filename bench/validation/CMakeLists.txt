# The cross-check of our engine against Bullet on the same Model
# (docs/validation.md): the four scenarios, the run of `ubot crosscheck` and
# its text and JSON report; scenario 4 also against MuJoCo (the peers' episode
# engines). Built only when CMake found Bullet.
if(UBOT_HAVE_BULLET)
  add_library(ubot_validation
    crosscheck_kinematics.cpp
    free_flight_exact.cpp
    crosscheck_contacts.cpp
    crosscheck_gaits.cpp
    divergence.cpp
    spread.cpp
    spread_format.cpp
    spread_compare.cpp
    crosscheck_run.cpp
    crosscheck_format.cpp
  )
  target_link_libraries(ubot_validation PUBLIC ubot_peer_bullet ubot_bench_peers ubot_robots nlohmann_json::nlohmann_json
                                        PUBLIC ubot_bench_core)
endif()
