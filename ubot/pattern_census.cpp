#include "pattern_census.hpp"

#include <algorithm>

#include "evolve_experiment.hpp"
#include "search/experiment_reader.hpp"

namespace ubot {

ExperimentPatterns experimentPatterns(const std::string& dir, std::size_t top) {
  const search::ExperimentSummary summary = search::readExperiment(dir, top);
  const std::string file = dir + "/experiment.json";
  if (!summary.record.contains("options")) throw InputError(file + ": no field 'options'");
  EvolveOptions options = optionsFromJson(summary.record.at("options"), file);
  const Experiment e = resolveExperiment(options);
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

}  // namespace ubot
