#include "pattern_census.hpp"

#include <algorithm>
#include <tuple>

#include "evolve_experiment.hpp"
#include "search/experiment_reader.hpp"

namespace ubot {

ExperimentPatterns experimentPatterns(const std::string& dir, std::size_t top) {
  const search::ExperimentSummary summary = search::readExperiment(dir, top);
  const std::string file = dir + "/experiment.json";
  const Experiment e = resolveExperiment(storedExperimentOptions(summary.record, file));
  const FitnessOracle& oracle = *e.oracle;
  const std::vector<Pattern>& all = allPatterns();

  ExperimentPatterns out;
  out.dir = dir;
  out.algorithm = summary.algorithm;
  out.frequency.assign(all.size(), 0);
  for (const search::RunSummary& run : summary.runs) {
    if (!run.complete) continue;
    RunPatterns r;
    r.run = run.run;
    std::vector<double> genes;
    for (const std::vector<double>& g : run.top_genes) genes.insert(genes.end(), g.begin(), g.end());
    if (!run.top_genes.empty())
      for (const GaitPattern& g : classifyGaits(oracle, genes, static_cast<int>(run.top_genes.size()))) {
        r.results.push_back(g.pattern);
        r.features.push_back(g.features);
      }
    r.distances = run.top_objectives;
    for (Pattern p : all)
      if (p != Pattern::None && std::find(r.results.begin(), r.results.end(), p) != r.results.end())
        r.distinct.push_back(p);
    for (Pattern p : r.results) ++out.frequency[static_cast<std::size_t>(p)];
    ++out.runs_with[std::min<std::size_t>(r.distinct.size(), 4)];
    out.runs.push_back(std::move(r));
  }
  return out;
}

namespace {

std::vector<double> patternCounts(const ExperimentPatterns& e) {
  std::vector<double> n;
  for (const RunPatterns& r : e.runs) n.push_back(static_cast<double>(r.distinct.size()));
  return n;
}

}  // namespace

std::vector<PatternCountTest> patternCountTests(const std::vector<ExperimentPatterns>& experiments) {
  std::vector<PatternCountTest> out;
  for (std::size_t a = 0; a < experiments.size(); ++a)
    for (std::size_t b = a + 1; b < experiments.size(); ++b) {
      const std::vector<double> x = patternCounts(experiments[a]), y = patternCounts(experiments[b]);
      if (x.size() < 2 || y.size() < 2) continue;
      out.push_back({a, b, search::stats::mean(x), search::stats::mean(y), search::stats::mannWhitneyU(x, y)});
    }
  return out;
}

std::vector<PatternDistance> patternDistances(const std::vector<ExperimentPatterns>& experiments) {
  std::vector<PatternDistance> out;
  for (Pattern p : allPatterns()) {
    PatternDistance d;
    d.pattern = p;
    std::vector<double> x;
    for (std::size_t e = 0; e < experiments.size(); ++e)
      for (const RunPatterns& r : experiments[e].runs) {
        bool in_run = false;
        for (std::size_t k = 0; k < r.results.size() && k < r.distances.size(); ++k) {
          if (r.results[k] != p) continue;
          in_run = true;
          if (x.empty() || r.distances[k] > d.max)
            std::tie(d.max, d.max_experiment, d.max_run, d.max_rank) = std::tuple(r.distances[k], e, r.run, k + 1);
          x.push_back(r.distances[k]);
        }
        d.runs += in_run ? 1 : 0;
      }
    if (x.empty()) continue;
    d.results = x.size();
    d.mean = search::stats::mean(x);
    d.sd = x.size() > 1 ? search::stats::sd(x) : 0.0;
    out.push_back(d);
  }
  return out;
}

}  // namespace ubot
