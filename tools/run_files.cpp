#include "run_files.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>

#include "arguments.hpp"

namespace tools {

namespace search = ubot::search;

RunFiles runFiles(const std::string& dir, std::size_t run) {
  char stem[32];
  std::snprintf(stem, sizeof stem, "run-%03zu-", run);
  const std::string base = (dir.empty() ? std::string() : dir + "/") + stem;
  return {base + "state.json", base + "generations.csv", base + "results.csv"};
}

std::string exactNumber(double x) {
  if (std::isnan(x)) return "nan";
  char text[32];
  const auto [end, ec] = std::to_chars(text, text + sizeof text, x);
  return std::string(text, end);
}

std::string generationsCsv(const std::vector<search::GenerationRecord>& history) {
  std::string csv = "generation,evaluations,best_objective,archive_size,mean_sparseness,threshold,species,failed\n";
  for (const search::GenerationRecord& r : history) {
    csv += std::to_string(r.generation) + ',' + std::to_string(r.evaluations) + ',' + exactNumber(r.best_objective) +
           ',' + std::to_string(r.archive_size) + ',' + exactNumber(r.mean_sparseness) + ',' +
           exactNumber(r.threshold) + ',' + std::to_string(r.species) + ',' + std::to_string(r.failed) + '\n';
  }
  return csv;
}

std::vector<search::Individual> resultList(const search::SearchRun& run) {
  std::vector<search::Individual> list;
  const search::Algorithm a = run.config().algorithm;
  if (a == search::Algorithm::bsb_pso || a == search::Algorithm::hybrid)
    list = run.archive().entries();
  if (a != search::Algorithm::bsb_pso)
    list.insert(list.end(), run.swarm().pbest.begin(), run.swarm().pbest.end());
  std::set<std::uint64_t> seen;
  std::vector<search::Individual> kept;
  for (search::Individual& ind : list)
    if (!ind.empty() && !ind.failed && seen.insert(ind.id).second) kept.push_back(std::move(ind));
  std::stable_sort(kept.begin(), kept.end(),
                   [](const search::Individual& x, const search::Individual& y) { return x.objective > y.objective; });
  return kept;
}

std::string resultsCsv(const std::vector<search::Individual>& results, const std::vector<ubot::GeneRange>& genes,
                       std::size_t behaviour_dim, std::size_t particles) {
  std::string csv = "rank,id,generation,objective";
  for (const ubot::GeneRange& g : genes) csv += ',' + g.name;
  for (std::size_t k = 1; k <= behaviour_dim; ++k) csv += ",b" + std::to_string(k);
  csv += '\n';
  for (std::size_t i = 0; i < results.size(); ++i) {
    const search::Individual& ind = results[i];
    // Ids are given out in order, `particles` per generation.
    csv += std::to_string(i + 1) + ',' + std::to_string(ind.id) + ',' + std::to_string((ind.id - 1) / particles) +
           ',' + exactNumber(ind.objective);
    for (double x : ind.genes) csv += ',' + exactNumber(x);
    for (double x : ind.behaviour) csv += ',' + exactNumber(x);
    csv += '\n';
  }
  return csv;
}

void writeTables(const RunFiles& files, const search::SearchRun& run, const std::vector<ubot::GeneRange>& genes,
                 std::size_t behaviour_dim) {
  writeFileAtomically(files.generations, generationsCsv(run.history()));
  writeFileAtomically(files.results, resultsCsv(resultList(run), genes, behaviour_dim, run.config().pso.particles));
}

void saveRun(const RunFiles& files, const search::SearchRun& run, const std::vector<ubot::GeneRange>& genes,
             std::size_t behaviour_dim) {
  writeFileAtomically(files.state, run.save().dump() + "\n");
  writeTables(files, run, genes, behaviour_dim);
}

}  // namespace tools
