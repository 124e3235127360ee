# `ubot bench` (the episodes in our engine and the peers) and the Google
# Benchmarks (docs/performance.md); the cross-check against Bullet
# (validation/, docs/validation.md).
add_library(ubot_bench_core bench_case.cpp bench_ours.cpp bench_evolve.cpp bench_fidelity.cpp
                            validation/crosscheck_stats.cpp)
target_link_libraries(ubot_bench_core PUBLIC ubot_robots nlohmann_json::nlohmann_json PRIVATE TBB::tbb)

add_subdirectory(peers)
add_subdirectory(validation)

# `ubot bench`'s run, ours then the peers, and its report.
add_library(ubot_bench bench_run.cpp bench_report.cpp bench_scaling.cpp)
target_link_libraries(ubot_bench PUBLIC ubot_bench_peers nlohmann_json::nlohmann_json PRIVATE TBB::tbb)

# Our engine: the whole step for worm-4/8/16 at batch 1 .. 256, and its
# components (bench_components.cpp: the one file to adapt when they change).
add_executable(ubot_bench_engine bench_step.cpp bench_components.cpp bench_worms.cpp)
target_link_libraries(ubot_bench_engine PRIVATE ubot_bench_core benchmark::benchmark_main)

# Ours, MuJoCo and Bullet stepping worm-8 with the same genes, in one run.
add_executable(ubot_bench_peers_step bench_peers.cpp bench_worms.cpp)
target_link_libraries(ubot_bench_peers_step PRIVATE ubot_bench_peers benchmark::benchmark_main)
if(UBOT_HAVE_MUJOCO)
  target_compile_definitions(ubot_bench_peers_step PRIVATE UBOT_HAVE_MUJOCO)
endif()
if(UBOT_HAVE_BULLET)
  target_compile_definitions(ubot_bench_peers_step PRIVATE UBOT_HAVE_BULLET)
endif()
