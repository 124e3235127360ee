#pragma once
// Reads what `ubot stats` needs from an experiment directory written by
// `ubot evolve`: experiment.json and each run's two CSV tables.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace tools {

struct RunSummary {
  std::size_t run = 0;
  bool complete = false;             // every generation of the budget is in its table
  std::vector<double> best_so_far;   // per generation
  std::vector<std::vector<double>> top_behaviours;  // of the best results, best first
};

struct ExperimentSummary {
  std::string dir;
  std::string algorithm, robot, controller;
  int behaviour = 0;
  std::size_t generations = 0;  // per run
  std::vector<RunSummary> runs;
};

// InputError naming the file when something is missing or malformed. `top`:
// how many results per run to keep.
ExperimentSummary readExperiment(const std::string& dir, std::size_t top);

}  // namespace tools
