// ubot patterns: per run the distinct patterns among its best results, per
// experiment the paper's Table 3 and the class frequencies; with --clusters
// the k-medoids clusters of all those results beside the rule classes.
#include "patterns_command.hpp"

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "ubot/pattern_census.hpp"
#include "ubot/pattern_clusters.hpp"

namespace tools {

void addPatternsCommand(CLI::App& app, PatternsOptions& o) {
  CLI::App* c = app.add_subcommand("patterns", "Classify the locomotion patterns of the best results of experiments "
                                               "written by ubot evolve (the paper's Table 3)");
  c->footer(
      "Each complete run's best --top results are re-simulated and classified (docs/patterns.md); a run's\n"
      "patterns are its distinct classes other than 'none'.\n"
      "--clusters also clusters all classified results of the experiments together by their standardised motion\n"
      "features (k-medoids, k by the mean silhouette); with --json the output is then an object with\n"
      "'experiments' (the array printed without --clusters) and 'clusters'.\n"
      "Example: ubot patterns bsb-b1 ob-b1 --top 20 --clusters");
  c->add_option("dirs", o.dirs, "Experiment directories (ubot evolve --out)")->required();
  c->add_option("--top", o.top, "Results per run")->capture_default_str();
  c->add_flag("--json", o.json, "Print the figures as JSON");
  CLI::Option* clusters = c->add_flag("--clusters", o.clusters, "Also cluster the results by their motion features");
  c->add_option("--kmax", o.kmax, "Largest number of clusters tried (at most results - 1)")
      ->capture_default_str()
      ->needs(clusters);
}

namespace {

constexpr std::size_t kDistinctiveShown = 3;  // standardised features shown per medoid

std::string classCounts(const std::vector<int>& counts) {
  std::string text;
  const std::vector<ubot::Pattern>& all = ubot::allPatterns();
  for (std::size_t p = 0; p < all.size(); ++p)
    if (counts[p] > 0) text += (text.empty() ? "" : ", ") + ubot::patternName(all[p]) + " " + std::to_string(counts[p]);
  return text;
}

nlohmann::json distancesJson(const std::vector<ubot::PatternDistance>& ds) {
  nlohmann::json j = nlohmann::json::object();
  for (const ubot::PatternDistance& d : ds)
    j[ubot::patternName(d.pattern)] = {{"results", d.results}, {"runs", d.runs}, {"mean", d.mean}, {"sd", d.sd},
                                       {"max", d.max}, {"max_run", d.max_run}, {"max_rank", d.max_rank}};
  return j;
}

// One line per class: how many results and runs, their distances, where the longest is.
void printDistances(const std::vector<ubot::PatternDistance>& ds, const std::vector<ubot::ExperimentPatterns>& found,
                    bool name_experiment) {
  for (const ubot::PatternDistance& d : ds) {
    std::printf("    %-16s %4zu results in %3zu runs, %.2f +- %.2f, max %.2f (", ubot::patternName(d.pattern).c_str(),
                d.results, d.runs, d.mean, d.sd, d.max);
    if (name_experiment) std::printf("%s ", found[d.max_experiment].dir.c_str());
    std::printf("run %zu rank %zu)\n", d.max_run, d.max_rank);
  }
}

nlohmann::json clustersJson(const ubot::CensusClusters& cc) {
  const ubot::GaitClusters& c = cc.clusters;
  nlohmann::json j{{"results", c.cluster.size()}, {"features", c.features}, {"k", c.k}};
  for (std::size_t i = 0; i < c.silhouette.size(); ++i) j["silhouette"][std::to_string(i + 2)] = c.silhouette[i];
  j["clusters"] = nlohmann::json::array();
  for (std::size_t k = 0; k < c.clusters.size(); ++k) {
    const ubot::GaitCluster& g = c.clusters[k];
    const ubot::GaitSource& m = cc.sources[g.medoid];
    nlohmann::json x{{"cluster", k + 1},
                     {"size", g.size},
                     {"classes", nlohmann::json::object()},
                     {"medoid", {{"dir", m.dir}, {"run", m.run}, {"rank", m.rank}}},
                     {"distinctive", nlohmann::json::array()}};
    const std::vector<ubot::Pattern>& all = ubot::allPatterns();
    for (std::size_t p = 0; p < all.size(); ++p)
      if (g.classes[p] > 0) x["classes"][ubot::patternName(all[p])] = g.classes[p];
    for (const ubot::FeatureScore& f : ubot::distinctiveFeatures(c, g.medoid, kDistinctiveShown))
      x["distinctive"].push_back({{"feature", f.feature}, {"z", f.z}});
    j["clusters"].push_back(x);
  }
  j["gaits"] = nlohmann::json::array();
  for (std::size_t i = 0; i < cc.sources.size(); ++i)
    j["gaits"].push_back({{"dir", cc.sources[i].dir}, {"run", cc.sources[i].run}, {"rank", cc.sources[i].rank},
                          {"cluster", c.cluster[i] + 1}});
  return j;
}

void printClusters(const ubot::CensusClusters& cc) {
  const ubot::GaitClusters& c = cc.clusters;
  std::printf("\nclusters of all %zu results (k-medoids on %zu standardised motion features, k by mean silhouette)\n",
              c.cluster.size(), c.features.size());
  std::printf("  mean silhouette per k:");
  for (std::size_t i = 0; i < c.silhouette.size(); ++i) std::printf(" %zu %.3f", i + 2, c.silhouette[i]);
  std::printf("\n  chosen k = %zu\n", c.k);
  for (std::size_t k = 0; k < c.clusters.size(); ++k) {
    const ubot::GaitCluster& g = c.clusters[k];
    const ubot::GaitSource& m = cc.sources[g.medoid];
    std::printf("  cluster %zu: %zu result%s: %s\n", k + 1, g.size, g.size == 1 ? "" : "s", classCounts(g.classes).c_str());
    std::printf("    medoid %s run %zu rank %zu;", m.dir.c_str(), m.run, m.rank);
    for (const ubot::FeatureScore& f : ubot::distinctiveFeatures(c, g.medoid, kDistinctiveShown))
      std::printf(" %s %+.2f", f.feature.c_str(), f.z);
    std::printf("\n");
  }
}

}  // namespace

int runPatterns(const PatternsOptions& o) {
  if (o.top < 1) throw ubot::InputError("--top " + std::to_string(o.top) + ": allowed 1 or more");
  if (o.clusters && o.kmax < 2) throw ubot::InputError("--kmax " + std::to_string(o.kmax) + ": allowed 2 or more");
  const std::vector<ubot::Pattern>& all = ubot::allPatterns();
  const char* bins[] = {"0", "1", "2", "3", ">3"};
  nlohmann::json j = nlohmann::json::array();
  std::vector<ubot::ExperimentPatterns> found;  // kept for --clusters
  for (const std::string& dir : o.dirs) {
    const ubot::ExperimentPatterns& e = found.emplace_back(ubot::experimentPatterns(dir, static_cast<std::size_t>(o.top)));
    if (o.json) {
      nlohmann::json x;
      x["dir"] = e.dir;
      x["algorithm"] = e.algorithm;
      x["runs"] = nlohmann::json::array();
      for (const ubot::RunPatterns& r : e.runs) {
        nlohmann::json run{{"run", r.run}, {"patterns", nlohmann::json::array()}, {"results", nlohmann::json::array()}};
        for (ubot::Pattern p : r.distinct) run["patterns"].push_back(ubot::patternName(p));
        for (ubot::Pattern p : r.results) run["results"].push_back(ubot::patternName(p));
        x["runs"].push_back(run);
      }
      for (int b = 0; b < 5; ++b) x["runs_with"][bins[b]] = e.runs_with[b];
      for (std::size_t p = 0; p < all.size(); ++p) x["frequency"][ubot::patternName(all[p])] = e.frequency[p];
      x["distances"] = distancesJson(ubot::patternDistances({e}));
      j.push_back(x);
      continue;
    }
    std::printf("%s (%s), %zu complete runs, top %d results each\n", e.dir.c_str(), e.algorithm.c_str(),
                e.runs.size(), o.top);
    for (const ubot::RunPatterns& r : e.runs) {
      std::printf("  run %3zu: %zu pattern%s", r.run, r.distinct.size(), r.distinct.size() == 1 ? "" : "s");
      for (std::size_t k = 0; k < r.distinct.size(); ++k)
        std::printf("%s%s", k == 0 ? ": " : ", ", ubot::patternName(r.distinct[k]).c_str());
      std::printf("\n");
    }
    std::printf("  runs with 0 / 1 / 2 / 3 / >3 patterns: %d / %d / %d / %d / %d\n", e.runs_with[0], e.runs_with[1],
                e.runs_with[2], e.runs_with[3], e.runs_with[4]);
    std::printf("  results per class:");
    for (std::size_t p = 0; p < all.size(); ++p) std::printf(" %s %d", ubot::patternName(all[p]).c_str(), e.frequency[p]);
    std::printf("\n  distance (m) per class:\n");
    printDistances(ubot::patternDistances({e}), found, false);
  }
  if (!o.json && found.size() > 1) {
    std::printf("\ndistinct patterns per run, two-sided Mann-Whitney U (normal approximation):\n");
    for (const ubot::PatternCountTest& t : ubot::patternCountTests(found))
      std::printf("  %s (mean %.2f) vs %s (mean %.2f): U %.1f, p %.4f\n", found[t.a].dir.c_str(), t.mean_a,
                  found[t.b].dir.c_str(), t.mean_b, t.test.u, t.test.p);
    std::printf("\ndistance (m) per class, the results of all %zu experiments together:\n", found.size());
    printDistances(ubot::patternDistances(found), found, true);
  }
  if (!o.clusters) {
    if (o.json) std::cout << j.dump(2) << "\n";
    return 0;
  }
  const ubot::CensusClusters cc = ubot::clusterCensus(found, static_cast<std::size_t>(o.kmax));
  if (o.json)
    std::cout << nlohmann::json{{"experiments", j}, {"clusters", clustersJson(cc)}}.dump(2) << "\n";
  else
    printClusters(cc);
  return 0;
}

}  // namespace tools
