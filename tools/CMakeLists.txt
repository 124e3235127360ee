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
# ubot coevolve: configurations and their control evolved together (docs/coevolution.md).
target_sources(ubot PRIVATE coevolve_command.cpp)
target_link_libraries(ubot PRIVATE ubot_bench)
# The cross-check against Bullet, when CMake found it (bench/validation, docs/validation.md).
if(UBOT_HAVE_BULLET)
  target_link_libraries(ubot PRIVATE ubot_validation)
  target_compile_definitions(ubot PRIVATE UBOT_HAVE_BULLET)
endif()
# MPI ranks sharing the runs of ubot evolve and ubot reproduce (docs/cluster.md),
# when CMake finds MPI (Debian: libopenmpi-dev); without it ubot runs alone.
target_sources(ubot PRIVATE mpi_ranks.cpp)
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  target_link_libraries(ubot PRIVATE MPI::MPI_CXX)
  target_compile_definitions(ubot PRIVATE UBOT_HAVE_MPI)
  set(UBOT_HAVE_MPI ON CACHE INTERNAL "")
  set(UBOT_MPIEXEC "${MPIEXEC_EXECUTABLE}" CACHE INTERNAL "")
else()
  message(STATUS "MPI NOT found (Debian: libopenmpi-dev): ubot runs without mpirun")
  set(UBOT_HAVE_MPI OFF CACHE INTERNAL "")
endif()
