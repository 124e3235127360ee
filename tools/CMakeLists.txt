# The `ubot` command line.
add_executable(ubot main.cpp sim_command.cpp arguments.cpp crosscheck_command.cpp)
target_link_libraries(ubot PRIVATE ubot_robots CLI11::CLI11 nlohmann_json::nlohmann_json)
target_sources(ubot PRIVATE draw_command.cpp export_command.cpp)
# ubot evolve and ubot stats: the search over the fitness oracle (docs/search.md).
target_sources(ubot PRIVATE evolve_command.cpp interrupt.cpp progress.cpp stats_command.cpp)
# ubot reproduce: a grid of experiments and the verdicts on its claims (docs/reproduction.md).
target_sources(ubot PRIVATE reproduce_command.cpp)
# ubot classify: locomotion patterns of gaits (docs/patterns.md).
target_sources(ubot PRIVATE classify_command.cpp patterns_command.cpp)
# ubot report and ubot view: HTML pages of a study and of one gait (docs/report.md).
target_sources(ubot PRIVATE report_command.cpp view_command.cpp)
target_link_libraries(ubot PRIVATE ubot_search)
# ubot bench: our engine, and the peers that CMake found (bench/, bench/peers).
target_sources(ubot PRIVATE bench_command.cpp)
target_link_libraries(ubot PRIVATE ubot_bench)
# The cross-check against Bullet, when CMake found it (bench/validation, docs/validation.md).
if(UBOT_HAVE_BULLET)
  target_link_libraries(ubot PRIVATE ubot_validation)
  target_compile_definitions(ubot PRIVATE UBOT_HAVE_BULLET)
endif()
