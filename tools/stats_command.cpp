// ubot stats: compares experiments written by ubot evolve (docs/experiments.md,
// "Comparing experiments"): best distance, generations to a threshold,
// diversity of each run's best results, the three two-sample tests, and with
// --patterns the rule patterns per run.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

#include "search/file_io.hpp"
#include "stats_command.hpp"
#include "ubot/oracle_problem.hpp"
#include "ubot/stats_report.hpp"

namespace tools {

namespace search = ubot::search;
namespace stats = ubot::search::stats;

void addStatsCommand(CLI::App& app, StatsOptions& o) {
  CLI::App* c = app.add_subcommand("stats", "Compare experiments written by ubot evolve: best distance, generations "
                                            "to a threshold, diversity, t-tests and Mann-Whitney U");
  c->footer(
      "Only complete runs count. A run that never reaches the threshold counts as the full budget of generations\n"
      "in the mean (a lower bound); the number that reached it is shown beside it. Diversity: the mean pairwise\n"
      "Euclidean distance of the behaviour vectors of a run's best --top results. p-values are two-sided.\n"
      "Example: ubot stats bsb-b1 ob-b1 --threshold 3 --csv comparison.csv");
  c->add_option("dirs", o.dirs, "Experiment directories (ubot evolve --out)")->required();
  c->add_option("--threshold", o.threshold, "Distance in m for 'generations until reached'")->capture_default_str();
  c->add_option("--top", o.top, "Results per run in the diversity figure")->capture_default_str();
  c->add_option("--space", o.space,
                "Behaviour space (1-4) in which diversity is measured, the same for every experiment")
      ->capture_default_str();
  c->add_option("--csv", o.csv, "Also write the figures to this CSV file (experiment,other,run,statistic,value)");
  c->add_flag("--patterns", o.patterns,
              "Also count the distinct rule patterns ('none' not counted) among each run's best --top results, "
              "as ubot patterns does. Off by default because it re-simulates every one of those results: about "
              "0.1 s each for 10 s episodes of worm-8 (14 s for two experiments of 3 runs at --top 20, against "
              "0.03 s without)");
}

namespace {

std::string fixed(double x, int digits) {
  if (!std::isfinite(x)) return "n/a";  // e.g. a run in which every evaluation failed
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, x);
  return text;
}

std::string pValue(double p) {
  if (std::isnan(p)) return "n/a";
  char text[32];
  std::snprintf(text, sizeof text, p < 1e-4 ? "%.2e" : "%.4f", p);
  return text;
}

}  // namespace

int runStats(const StatsOptions& o) {
  if (o.space < 1 || o.space > 4) throw ubot::InputError("--space " + std::to_string(o.space) + ": allowed 1, 2, 3, 4");
  const search::DiversitySpace space{ubot::behaviourColumnPrefix(o.space), "behaviour " + std::to_string(o.space)};
  const ubot::StatsReport report = ubot::statsReport(o.dirs, o.threshold, o.top, space, o.patterns);
  const search::ExperimentComparison& comparison = report.comparison;
  const std::string t = fixed(o.threshold, 2);
  int w = 10;  // width of the experiment column
  for (const std::string& dir : o.dirs) w = std::max(w, static_cast<int>(dir.size()));
  std::printf("%-*s %-8s %4s  %-18s %8s  %10s %9s %9s  %9s%s\n", w, "experiment", "alg", "runs", "best distance (m)",
              "median", ("reach " + t).c_str(), "gens mean", "(reached)", "diversity", o.patterns ? "  patterns" : "");
  for (std::size_t e = 0; e < comparison.experiments.size(); ++e) {
    const search::ExperimentFigures& f = comparison.experiments[e];
    const std::size_t n = f.best.size();
    const stats::ReachSummary& reach = f.reach_summary;
    char runs[32];
    std::snprintf(runs, sizeof runs, "%zu", n);
    char reached[32];
    std::snprintf(reached, sizeof reached, "%zu/%zu", reach.reached, n);
    const std::string patterns = o.patterns ? "  " + fixed(ubot::meanPatternCount(report.patterns[e]), 2) : "";
    // Figures of no runs are "n/a", never a 0 that reads as a measurement.
    const auto known = [](bool any, const std::string& text) { return any ? text : std::string("n/a"); };
    std::printf("%-*s %-8s %4s  %-18s %8s  %10s %9s %9s  %9s%s\n", w, f.summary.dir.c_str(), f.summary.algorithm.c_str(),
                runs, known(n > 0, fixed(f.best_mean, 4) + " ± " + fixed(f.best_sd, 4)).c_str(),
                known(n > 0, fixed(f.best_median, 4)).c_str(), reached,
                known(n > 0, fixed(reach.mean_counting_budget, 1)).c_str(),
                known(reach.reached > 0, fixed(reach.mean_of_reached, 1)).c_str(),
                known(n > 0, fixed(f.diversity_mean, 4)).c_str(), patterns.c_str());
    if (n < f.summary.runs.size())
      std::printf("  (%zu of %zu runs incomplete, left out)\n", f.summary.runs.size() - n, f.summary.runs.size());
  }
  std::printf("\ngenerations until the best distance first reached %s m, per run ('-': never):\n", t.c_str());
  for (const search::ExperimentFigures& f : comparison.experiments) {
    std::printf("  %s:", f.summary.dir.c_str());
    for (const std::optional<std::size_t>& g : f.reach) g ? std::printf(" %zu", *g) : std::printf(" -");
    std::printf("\n");
  }
  std::printf("\ndiversity: mean pairwise distance of each run's top %d results in the %s space\n", o.top,
              space.label.c_str());
  const bool any_grid = std::any_of(comparison.experiments.begin(), comparison.experiments.end(),
                                    [](const search::ExperimentFigures& f) { return !f.coverage.empty(); });
  if (any_grid) {
    std::printf("\nquality diversity (map-elites), the last generation's grid, mean ± sd over complete runs:\n");
    for (const search::ExperimentFigures& f : comparison.experiments) {
      if (f.coverage.empty()) continue;
      std::printf("  %s: coverage %s ± %s (filled cells / cells), QD-score %s ± %s (sum of the elites' distances, m)\n",
                  f.summary.dir.c_str(), fixed(f.coverage_mean, 4).c_str(), fixed(f.coverage_sd, 4).c_str(),
                  fixed(f.qd_score_mean, 4).c_str(), fixed(f.qd_score_sd, 4).c_str());
    }
  }
  if (o.patterns) {
    std::printf("\npatterns: distinct rule classes ('none' not counted) among each run's top %d results\n", o.top);
    for (const ubot::ExperimentPatterns& p : report.patterns) {
      std::printf("  %s: mean %s; runs with 0 / 1 / 2 / 3 / >3 patterns: %d / %d / %d / %d / %d; per run:",
                  p.dir.c_str(), fixed(ubot::meanPatternCount(p), 2).c_str(), p.runs_with[0], p.runs_with[1],
                  p.runs_with[2], p.runs_with[3], p.runs_with[4]);
      for (const ubot::RunPatterns& r : p.runs) std::printf(" %zu", r.distinct.size());
      std::printf("\n");
    }
  }
  if (!comparison.pairs.empty()) {
    std::printf("\nbest distance, two-sided p-values (unpaired tests: each experiment draws its own runs):\n"
                "%-*s %-*s %10s %10s %14s\n", w, "experiment", w, "other", "Student t", "Welch t", "Mann-Whitney U");
    for (const search::PairComparison& p : comparison.pairs) {
      const stats::Comparison& c = p.tests;
      std::printf("%-*s %-*s %10s %10s %14s\n", w, comparison.experiments[p.a].summary.dir.c_str(), w,
                  comparison.experiments[p.b].summary.dir.c_str(), pValue(c.student.p).c_str(),
                  pValue(c.welch.p).c_str(), pValue(c.mann_whitney.p).c_str());
      if (p.same_streams)
        std::printf("  (these two share seed and stream: run r of each started from the same swarm, so the samples "
                    "are paired, not independent)\n");
    }
  }
  if (!o.csv.empty()) {
    search::writeFileAtomically(o.csv, ubot::statsCsv(report));
    std::printf("\nwrote %s\n", o.csv.c_str());
  }
  return 0;
}

}  // namespace tools
