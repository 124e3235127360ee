#pragma once
// Reads an experiment directory back (written by ExperimentRunner, e.g. by
// `ubot evolve`): experiment.json and each run's two CSV tables.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ubot::search {

struct RunSummary {
  std::size_t run = 0;
  bool complete = false;             // every generation of the budget is in its table
  std::vector<double> best_so_far;   // per generation
  // MAP-Elites (its table's columns; empty for the others): per generation.
  std::vector<double> coverage, qd_score;
  // Of the best results (best first), up to the `top` asked for; complete runs only.
  std::vector<std::vector<double>> top_genes, top_behaviours, top_descriptors;
  std::vector<double> top_objectives;
};

struct ExperimentSummary {
  std::string dir;
  nlohmann::json record;  // experiment.json as stored
  std::string algorithm;
  std::size_t behaviour_dim = 0;
  std::vector<std::string> descriptor_names;  // the results' recorded columns
  std::size_t generations = 0;  // per run
  std::vector<RunSummary> runs;
};

// InputError naming the file when something is missing or malformed. `top`:
// how many results per complete run to keep.
ExperimentSummary readExperiment(const std::string& dir, std::size_t top);

}  // namespace ubot::search
