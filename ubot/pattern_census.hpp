#pragma once
// The paper's Table 3 by machine: the locomotion patterns among each run's
// best results in experiments written by `ubot evolve` (docs/patterns.md).
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "patterns.hpp"
#include "search/stats.hpp"

namespace ubot {

struct RunPatterns {
  std::size_t run = 0;
  std::vector<Pattern> results;   // per top result, best first
  std::vector<double> distances;  // per top result: its objective, the distance in m
  std::vector<MotionFeatures> features;  // per top result, the features its class came from
  std::vector<Pattern> distinct;  // the distinct classes among them but `none`, in vocabulary order
};

struct ExperimentPatterns {
  std::string dir;
  std::string algorithm;
  std::vector<RunPatterns> runs;         // complete runs only
  std::array<int, 5> runs_with{};        // runs with 0, 1, 2, 3 and more than 3 distinct patterns
  std::vector<int> frequency;            // per allPatterns() entry: results of that class, all runs
};

// Reads dir (InputError for a missing or malformed experiment), rebuilds its
// oracle from experiment.json's options, and classifies each complete run's
// best `top` results.
ExperimentPatterns experimentPatterns(const std::string& dir, std::size_t top);

// Distinct patterns per run, compared between two experiments: their means
// and the two-sided Mann–Whitney U test (normal approximation, ties and
// continuity corrected; search/stats.hpp).
struct PatternCountTest {
  std::size_t a = 0, b = 0;         // indices into the experiments given
  double mean_a = 0, mean_b = 0;
  search::stats::MannWhitney test{};
};
// Every pair of experiments with at least two complete runs each, in order.
std::vector<PatternCountTest> patternCountTests(const std::vector<ExperimentPatterns>& experiments);

// Which gaits are the fast ones: the distances of the results of each class,
// over all runs of the experiments given (classes without results left out).
struct PatternDistance {
  Pattern pattern = Pattern::None;
  std::size_t results = 0, runs = 0;  // runs: those with a result of this class
  double mean = 0, sd = 0, max = 0;   // sd 0 for a single result
  std::size_t max_experiment = 0, max_run = 0, max_rank = 0;  // where the longest is; rank from 1
};
std::vector<PatternDistance> patternDistances(const std::vector<ExperimentPatterns>& experiments);

}  // namespace ubot
