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

}  // namespace ubot
