#include "stats_report.hpp"

#include <cmath>
#include <limits>

#include "search/run_files.hpp"

namespace ubot {

StatsReport statsReport(const std::vector<std::string>& dirs, double threshold, int top,
                        const search::DiversitySpace& space, bool patterns) {
  StatsReport r;
  r.comparison = search::compareExperiments(dirs, threshold, top, space);
  if (patterns)
    for (const std::string& dir : dirs) r.patterns.push_back(experimentPatterns(dir, static_cast<std::size_t>(top)));
  return r;
}

double meanPatternCount(const ExperimentPatterns& e) {
  if (e.runs.empty()) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0;
  for (const RunPatterns& r : e.runs) sum += static_cast<double>(r.distinct.size());
  return sum / static_cast<double>(e.runs.size());
}

std::string statsCsv(const StatsReport& r) {
  std::string csv = search::comparisonCsv(r.comparison);
  const auto add = [&](const std::string& dir, const std::string& run, const std::string& name, double value) {
    csv += dir + ",," + run + ',' + name + ',' + (std::isnan(value) ? "" : search::exactNumber(value)) + '\n';
  };
  const char* bins[] = {"0", "1", "2", "3", "more_than_3"};
  for (const ExperimentPatterns& e : r.patterns) {
    add(e.dir, "", "patterns_mean", meanPatternCount(e));
    for (int b = 0; b < 5; ++b)
      add(e.dir, "", std::string("runs_with_") + bins[b] + "_patterns", static_cast<double>(e.runs_with[b]));
    for (const RunPatterns& run : e.runs)
      add(e.dir, std::to_string(run.run), "patterns", static_cast<double>(run.distinct.size()));
  }
  return csv;
}

}  // namespace ubot
