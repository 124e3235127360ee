# UBot: the module description, configurations, controllers and behaviours;
# builds engine models; the fitness oracle and `ubot evolve`'s experiments on it.
add_library(ubot_robots
  module_description.cpp
  configuration.cpp
  configuration_check.cpp
  robot.cpp
  catalogue.cpp
  drawing.cpp
  gait_strip.cpp
  svg_geometry.cpp
  export_mjcf.cpp
  export_urdf.cpp
  controller.cpp
  controller_expression.cpp
  precision.cpp
  behaviour.cpp
  episode.cpp
  episode_engine.cpp
  fitness_oracle.cpp
  named_oracle.cpp
  oracle_problem.cpp
  map_elites_options.cpp
  engine_laws.cpp
  evolve_experiment.cpp
  evolution.cpp
  trajectory.cpp
  motion_features.cpp
  patterns.cpp
  pattern_census.cpp
  pattern_clusters.cpp
  stats_report.cpp
  reproduction_grid.cpp
  reproduction.cpp
  reproduction_verdicts.cpp
)
# ubot coevolve: configurations and their control evolved together (docs/coevolution.md).
target_sources(ubot_robots PRIVATE
  configuration_json.cpp
  configuration_genome.cpp
  configuration_mutation.cpp
  coevolution.cpp
  coevolution_control.cpp
  coevolution_files.cpp
)
# ubot report and ubot view: self-contained HTML pages (docs/report.md).
target_sources(ubot_robots PRIVATE
  trajectory_encoding.cpp
  trajectory_csv.cpp
  report_figures.cpp
  web_page.cpp
  gait_view.cpp
  html_report.cpp
)
target_include_directories(ubot_robots PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ubot_robots PUBLIC ubot_engine ubot_search PRIVATE nlohmann_json::nlohmann_json TBB::tbb PkgConfig::MUPARSER)
# The controllers feed the step: compiled, like the engine, with
# -ffp-contract=off (here through ubot_engine's PUBLIC options).
target_compile_definitions(ubot_robots PRIVATE UBOT_DATA_DIR="${UBOT_DATA_DIR}" UBOT_VERSION="${PROJECT_VERSION}")
