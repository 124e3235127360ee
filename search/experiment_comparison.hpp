#pragma once
// Compares experiments read back from their directories (`ubot stats`): per
// experiment the best distance of each complete run, generations until a
// threshold, the diversity of each run's best results, and between every pair
// the three two-sample tests (docs/experiments.md, "Comparing experiments").
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "search/experiment_reader.hpp"
#include "search/experiment_stats.hpp"

namespace ubot::search {

struct ExperimentFigures {
  ExperimentSummary summary;
  // Per complete run, in run order.
  std::vector<std::size_t> run_index;
  std::vector<double> best;
  std::vector<std::optional<std::size_t>> reach;
  std::vector<double> diversity;
  // MAP-Elites: the last generation's coverage and QD-score; empty for the others.
  std::vector<double> coverage, qd_score;
  // Over the complete runs; NaN where undefined (sd of one run, none complete,
  // no quality-diversity columns).
  double best_mean = 0, best_sd = 0, best_median = 0, diversity_mean = 0;
  double coverage_mean = 0, coverage_sd = 0, qd_score_mean = 0, qd_score_sd = 0;
  stats::ReachSummary reach_summary;  // all zero when no run is complete
};

struct PairComparison {
  std::size_t a = 0, b = 0;  // indices into ExperimentComparison::experiments, a < b
  stats::Comparison tests;   // of the best distances
  // Both experiments drew their runs from the same (seed, stream): run r of
  // each started from the same swarm, so the samples are not independent
  // and the unpaired tests do not apply as they stand.
  bool same_streams = false;
};

// Where diversity is measured: the descriptor columns whose names start with
// `prefix` (e.g. "beh1_", behaviour 1 of `ubot evolve`), the same for every
// experiment; or, with an empty prefix, each experiment's own behaviour
// vector, allowed only when every experiment searched in the same one.
struct DiversitySpace {
  std::string prefix;
  std::string label;  // for people: "behaviour 1"
};

struct ExperimentComparison {
  double threshold = 0;  // objective units (m)
  std::size_t top = 0;
  DiversitySpace space;
  std::vector<ExperimentFigures> experiments;  // in the order given
  std::vector<PairComparison> pairs;           // every pair, (0,1), (0,2), ..., (1,2), ...
};

// InputError for a threshold that is not a finite positive number, top < 2,
// a directory name with ',' (it could not go in the CSV), an unreadable
// experiment, or one that does not record the diversity space.
ExperimentComparison compareExperiments(const std::vector<std::string>& dirs, double threshold, int top,
                                        const DiversitySpace& space);

// experiment,other,run,statistic,value — one row per figure, exact numbers
// (coverage and qd_score only for experiments that have them).
std::string comparisonCsv(const ExperimentComparison& c);

}  // namespace ubot::search
