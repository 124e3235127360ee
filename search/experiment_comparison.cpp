#include "search/experiment_comparison.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

#include "search/input_error.hpp"
#include "search/run_files.hpp"

namespace ubot::search {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The top results of a run as points of the diversity space.
std::vector<std::vector<double>> pointsIn(const ExperimentSummary& s, const RunSummary& r,
                                          const DiversitySpace& space) {
  if (space.prefix.empty()) return r.top_behaviours;
  std::vector<std::size_t> columns;
  for (std::size_t c = 0; c < s.descriptor_names.size(); ++c)
    if (s.descriptor_names[c].rfind(space.prefix, 0) == 0) columns.push_back(c);
  if (columns.empty())
    throw InputError(s.dir + ": its results record no " + space.label + " columns (" + space.prefix +
                     "*); diversity cannot be measured in one space. Re-run it with this ubot evolve");
  std::vector<std::vector<double>> points;
  for (const std::vector<double>& d : r.top_descriptors) {
    std::vector<double> p;
    for (std::size_t c : columns) p.push_back(d[c]);
    points.push_back(std::move(p));
  }
  return points;
}

ExperimentFigures figuresOf(ExperimentSummary s, double threshold, const DiversitySpace& space) {
  ExperimentFigures f;
  for (const RunSummary& r : s.runs) {
    if (!r.complete) continue;
    f.run_index.push_back(r.run);
    f.best.push_back(r.best_so_far.back());
    f.reach.push_back(stats::generationsToReach(r.best_so_far, threshold));
    f.diversity.push_back(stats::meanPairwiseDistance(pointsIn(s, r, space)));
    if (!r.coverage.empty()) {
      f.coverage.push_back(r.coverage.back());
      f.qd_score.push_back(r.qd_score.back());
    }
  }
  const std::size_t n = f.best.size();
  f.best_mean = n > 0 ? stats::mean(f.best) : kNaN;
  f.best_sd = n > 1 ? stats::sd(f.best) : kNaN;
  f.best_median = n > 0 ? stats::median(f.best) : kNaN;
  if (n > 0) f.reach_summary = stats::summariseReach(f.reach, s.generations);
  f.diversity_mean = n > 0 ? stats::mean(f.diversity) : kNaN;
  const std::size_t qd = f.coverage.size();
  f.coverage_mean = qd > 0 ? stats::mean(f.coverage) : kNaN;
  f.coverage_sd = qd > 1 ? stats::sd(f.coverage) : kNaN;
  f.qd_score_mean = qd > 0 ? stats::mean(f.qd_score) : kNaN;
  f.qd_score_sd = qd > 1 ? stats::sd(f.qd_score) : kNaN;
  f.summary = std::move(s);
  return f;
}

struct CsvRows {
  std::string text = "experiment,other,run,statistic,value\n";
  void add(const std::string& experiment, const std::string& other, const std::string& run, const std::string& name,
           double value) {
    text += experiment + ',' + other + ',' + run + ',' + name + ',' + (std::isnan(value) ? "" : exactNumber(value)) +
            '\n';
  }
};

std::pair<std::uint64_t, std::uint64_t> streamOf(const ExperimentSummary& s) {
  const nlohmann::json& search = s.record.at("search");
  return {search.value("seed", std::uint64_t{0}), search.value("stream", std::uint64_t{0})};
}

}  // namespace

ExperimentComparison compareExperiments(const std::vector<std::string>& dirs, double threshold, int top,
                                        const DiversitySpace& space) {
  if (!(threshold > 0 && std::isfinite(threshold))) throw InputError("--threshold: allowed a distance > 0 m");
  if (top < 2) throw InputError("--top " + std::to_string(top) + ": allowed 2 or more");
  for (const std::string& dir : dirs)
    if (dir.find(',') != std::string::npos) throw InputError(dir + ": a directory name with ',' cannot go in the CSV");
  ExperimentComparison c;
  c.threshold = threshold;
  c.top = static_cast<std::size_t>(top);
  c.space = space;
  std::vector<ExperimentSummary> read;
  for (const std::string& dir : dirs) read.push_back(readExperiment(dir, c.top));
  if (space.prefix.empty())
    for (const ExperimentSummary& s : read)
      if (s.record.value("behaviour", nlohmann::json::object()) != read.front().record.value("behaviour", nlohmann::json::object()))
        throw InputError(s.dir + " searched in another behaviour space than " + read.front().dir +
                         "; their diversity figures cannot be compared: measure both in one space");
  for (ExperimentSummary& s : read) c.experiments.push_back(figuresOf(std::move(s), threshold, space));
  for (std::size_t a = 0; a < c.experiments.size(); ++a)
    for (std::size_t b = a + 1; b < c.experiments.size(); ++b)
      c.pairs.push_back({a, b, stats::compare(c.experiments[a].best, c.experiments[b].best),
                         streamOf(c.experiments[a].summary) == streamOf(c.experiments[b].summary)});
  return c;
}

std::string comparisonCsv(const ExperimentComparison& c) {
  CsvRows csv;
  for (const ExperimentFigures& f : c.experiments) {
    const std::string& name = f.summary.dir;
    const std::size_t n = f.best.size();
    const stats::ReachSummary& reach = f.reach_summary;
    csv.add(name, "", "", "runs_complete", static_cast<double>(n));
    csv.add(name, "", "", "generations_per_run", static_cast<double>(f.summary.generations));
    csv.add(name, "", "", "best_mean", f.best_mean);
    csv.add(name, "", "", "best_sd", f.best_sd);
    csv.add(name, "", "", "best_median", f.best_median);
    csv.add(name, "", "", "threshold", c.threshold);
    csv.add(name, "", "", "reached", static_cast<double>(reach.reached));
    csv.add(name, "", "", "generations_to_threshold_mean", n > 0 ? reach.mean_counting_budget : kNaN);
    csv.add(name, "", "", "generations_to_threshold_mean_of_reached", reach.mean_of_reached);
    csv.add(name, "", "", "diversity_mean", f.diversity_mean);
    const bool qd = !f.coverage.empty();
    if (qd) {
      csv.add(name, "", "", "coverage_mean", f.coverage_mean);
      csv.add(name, "", "", "qd_score_mean", f.qd_score_mean);
    }
    for (std::size_t i = 0; i < n; ++i) {
      const std::string run = std::to_string(f.run_index[i]);
      csv.add(name, "", run, "best", f.best[i]);
      csv.add(name, "", run, "generations_to_threshold", f.reach[i] ? static_cast<double>(*f.reach[i]) : kNaN);
      csv.add(name, "", run, "diversity", f.diversity[i]);
      if (qd) {
        csv.add(name, "", run, "coverage", f.coverage[i]);
        csv.add(name, "", run, "qd_score", f.qd_score[i]);
      }
    }
  }
  for (const PairComparison& p : c.pairs) {
    const std::string& x = c.experiments[p.a].summary.dir;
    const std::string& y = c.experiments[p.b].summary.dir;
    const stats::Comparison& t = p.tests;
    csv.add(x, y, "", "student_t", t.student.t);
    csv.add(x, y, "", "student_p", t.student.p);
    csv.add(x, y, "", "welch_t", t.welch.t);
    csv.add(x, y, "", "welch_df", t.welch.df);
    csv.add(x, y, "", "welch_p", t.welch.p);
    csv.add(x, y, "", "mann_whitney_u", t.mann_whitney.u);
    csv.add(x, y, "", "mann_whitney_p", t.mann_whitney.p);
  }
  return csv.text;
}

}  // namespace ubot::search
