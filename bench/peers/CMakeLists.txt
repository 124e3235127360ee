# Peers: other engines built from our engine::Model, for the cross-check
# (bench/validation, docs/validation.md) and the speed comparisons
# (docs/performance.md). ubot_bench_peers runs their episodes in `ubot bench
# --peers`; it is always built and says which peers are missing.
add_library(ubot_bench_peers peer_engines.cpp peer_episodes.cpp peer_oracle.cpp)
target_link_libraries(ubot_bench_peers PUBLIC ubot_bench_core PRIVATE TBB::tbb)

# One peer, built only when CMake found it: the adapter ubot_peer_<name>
# (<name>_model.cpp, linked with the given libraries) and its episodes
# (<name>_episodes.cpp) in ubot_bench_peers, which then defines UBOT_HAVE_<NAME>.
function(ubot_add_peer name)
  add_library(ubot_peer_${name} ${name}_model.cpp)
  target_include_directories(ubot_peer_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
  target_link_libraries(ubot_peer_${name} PUBLIC ${ARGN})
  target_sources(ubot_bench_peers PRIVATE ${name}_episodes.cpp)
  target_link_libraries(ubot_bench_peers PUBLIC ubot_peer_${name})
  string(TOUPPER ${name} upper)
  target_compile_definitions(ubot_bench_peers PRIVATE UBOT_HAVE_${upper})
endfunction()

if(UBOT_HAVE_BULLET)
  ubot_add_peer(bullet ubot_engine PkgConfig::BULLET)  # ubot_peer_bullet
endif()
if(UBOT_HAVE_MUJOCO)
  ubot_add_peer(mujoco ubot_robots mujoco::mujoco)     # ubot_peer_mujoco
endif()
