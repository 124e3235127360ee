# The PSO family: OB-PSO, BSB-PSO (novelty), SPSO, hybrid, random search, and MAP-Elites;
# resumable runs, experiments of replicate runs saved every generation,
# statistics and verdicts. It knows nothing about physics: problems come in through search/problem.hpp.
add_library(ubot_search
  config.cpp
  config_json.cpp
  elite_grid.cpp
  experiment.cpp
  experiment_comparison.cpp
  experiment_reader.cpp
  experiment_stats.cpp
  file_io.cpp
  hexfloat.cpp
  kmedoids.cpp
  novelty_archive.cpp
  problem.cpp
  random.cpp
  run.cpp
  run_files.cpp
  run_json.cpp
  sparseness.cpp
  species.cpp
  stats.cpp
  swarm.cpp
  variation.cpp
  verdicts.cpp
)
# Headers are included as "search/....hpp".
target_include_directories(ubot_search PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(ubot_search PUBLIC nlohmann_json::nlohmann_json PRIVATE TBB::tbb)
target_compile_features(ubot_search PUBLIC cxx_std_20)
# No fused multiply-add contraction, so a seed gives the same run whether or
# not the build uses -march=native (UBOT_NATIVE).
target_compile_options(ubot_search PRIVATE -ffp-contract=off)
