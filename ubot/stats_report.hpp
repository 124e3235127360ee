#pragma once
// `ubot stats` with its optional pattern count: the comparison of search/
// (which knows nothing of robots) and, per run, the number of distinct rule
// patterns among its best results, which needs the gaits re-simulated.
#include <cstddef>
#include <string>
#include <vector>

#include "pattern_census.hpp"
#include "search/experiment_comparison.hpp"

namespace ubot {

struct StatsReport {
  search::ExperimentComparison comparison;
  // With patterns asked for, per experiment in the comparison's order; else empty.
  std::vector<ExperimentPatterns> patterns;
};

// compareExperiments, and with `patterns` experimentPatterns(dir, top) of each.
StatsReport statsReport(const std::vector<std::string>& dirs, double threshold, int top,
                        const search::DiversitySpace& space, bool patterns);

// Mean over the complete runs of their distinct patterns (`none` not
// counted); NaN without a complete run.
double meanPatternCount(const ExperimentPatterns& e);

// comparisonCsv, then with patterns per experiment `patterns_mean` and
// `runs_with_0_patterns` .. `runs_with_3_patterns`, `runs_with_more_than_3_patterns`,
// and per run `patterns`, in the same long form.
std::string statsCsv(const StatsReport& r);

}  // namespace ubot
