// ubot stats: compares experiments written by ubot evolve (docs/search.md,
// "Comparing experiments"): best distance, generations to a threshold,
// diversity of each run's best results, and the three two-sample tests.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

#include "arguments.hpp"
#include "evolve_command.hpp"
#include "experiment_reader.hpp"
#include "run_files.hpp"
#include "search/experiment_stats.hpp"
#include "ubot/module_description.hpp"

namespace tools {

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
  c->add_option("--csv", o.csv, "Also write the figures to this CSV file (experiment,other,run,statistic,value)");
}

namespace {

struct Figures {
  ExperimentSummary summary;
  std::vector<double> best;  // complete runs
  std::vector<std::optional<std::size_t>> reach;
  std::vector<double> diversity;
  std::vector<std::size_t> run_index;
};

Figures figuresOf(ExperimentSummary s, double threshold) {
  Figures f;
  for (const RunSummary& r : s.runs) {
    if (!r.complete) continue;
    f.run_index.push_back(r.run);
    f.best.push_back(r.best_so_far.back());
    f.reach.push_back(stats::generations_to_reach(r.best_so_far, threshold));
    f.diversity.push_back(stats::mean_pairwise_distance(r.top_behaviours));
  }
  f.summary = std::move(s);
  return f;
}

std::string fixed(double x, int digits) {
  if (std::isnan(x)) return "n/a";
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

struct CsvOut {
  std::string text = "experiment,other,run,statistic,value\n";
  void add(const std::string& experiment, const std::string& other, const std::string& run, const std::string& name,
           double value) {
    text += experiment + ',' + other + ',' + run + ',' + name + ',' + (std::isnan(value) ? "" : exactNumber(value)) +
            '\n';
  }
};

}  // namespace

int runStats(const StatsOptions& o) {
  if (!(o.threshold > 0 && std::isfinite(o.threshold))) throw ubot::InputError("--threshold: allowed a distance > 0 m");
  if (o.top < 2) throw ubot::InputError("--top " + std::to_string(o.top) + ": allowed 2 or more");
  for (const std::string& dir : o.dirs)
    if (dir.find(',') != std::string::npos) throw ubot::InputError(dir + ": a directory name with ',' cannot go in the CSV");
  std::vector<Figures> all;
  for (const std::string& dir : o.dirs)
    all.push_back(figuresOf(readExperiment(dir, static_cast<std::size_t>(o.top)), o.threshold));

  const std::string t = fixed(o.threshold, 2);
  int w = 10;  // width of the experiment column
  for (const std::string& dir : o.dirs) w = std::max(w, static_cast<int>(dir.size()));
  std::printf("%-*s %-8s %4s  %-18s %8s  %10s %9s %9s  %9s\n", w, "experiment", "alg", "runs", "best distance (m)",
              "median", ("reach " + t).c_str(), "gens mean", "(reached)", "diversity");
  CsvOut csv;
  for (const Figures& f : all) {
    const std::string& name = f.summary.dir;
    const std::size_t n = f.best.size();
    const double mean = n > 0 ? stats::mean(f.best) : NAN;
    const double sd = n > 1 ? stats::sd(f.best) : NAN;
    const double median = n > 0 ? stats::median(f.best) : NAN;
    stats::ReachSummary reach;
    if (n > 0) reach = stats::summarise_reach(f.reach, f.summary.generations);
    const double diversity = n > 0 ? stats::mean(f.diversity) : NAN;
    char runs[32];
    std::snprintf(runs, sizeof runs, "%zu", n);
    char reached[32];
    std::snprintf(reached, sizeof reached, "%zu/%zu", reach.reached, n);
    std::printf("%-*s %-8s %4s  %-18s %8s  %10s %9s %9s  %9s\n", w, name.c_str(), f.summary.algorithm.c_str(), runs,
                (fixed(mean, 4) + " ± " + fixed(sd, 4)).c_str(), fixed(median, 4).c_str(), reached,
                n > 0 ? fixed(reach.mean_counting_budget, 1).c_str() : "n/a", fixed(reach.mean_of_reached, 1).c_str(),
                fixed(diversity, 4).c_str());
    if (n < f.summary.runs.size())
      std::printf("  (%zu of %zu runs incomplete, left out)\n", f.summary.runs.size() - n, f.summary.runs.size());
    csv.add(name, "", "", "runs_complete", static_cast<double>(n));
    csv.add(name, "", "", "generations_per_run", static_cast<double>(f.summary.generations));
    csv.add(name, "", "", "best_mean", mean);
    csv.add(name, "", "", "best_sd", sd);
    csv.add(name, "", "", "best_median", median);
    csv.add(name, "", "", "threshold", o.threshold);
    csv.add(name, "", "", "reached", static_cast<double>(reach.reached));
    csv.add(name, "", "", "generations_to_threshold_mean", n > 0 ? reach.mean_counting_budget : NAN);
    csv.add(name, "", "", "generations_to_threshold_mean_of_reached", reach.mean_of_reached);
    csv.add(name, "", "", "diversity_mean", diversity);
    for (std::size_t i = 0; i < n; ++i) {
      const std::string run = std::to_string(f.run_index[i]);
      csv.add(name, "", run, "best", f.best[i]);
      csv.add(name, "", run, "generations_to_threshold", f.reach[i] ? static_cast<double>(*f.reach[i]) : NAN);
      csv.add(name, "", run, "diversity", f.diversity[i]);
    }
  }
  std::printf("\ngenerations until the best distance first reached %s m, per run ('-': never):\n", t.c_str());
  for (const Figures& f : all) {
    std::printf("  %s:", f.summary.dir.c_str());
    for (const std::optional<std::size_t>& g : f.reach) g ? std::printf(" %zu", *g) : std::printf(" -");
    std::printf("\n");
  }
  if (all.size() >= 2) {
    std::printf("\nbest distance, two-sided p-values:\n%-*s %-*s %10s %10s %14s\n", w, "experiment", w, "other",
                "Student t", "Welch t", "Mann-Whitney U");
    for (std::size_t a = 0; a < all.size(); ++a)
      for (std::size_t b = a + 1; b < all.size(); ++b) {
        const stats::Comparison c = stats::compare(all[a].best, all[b].best);
        const std::string& x = all[a].summary.dir;
        const std::string& y = all[b].summary.dir;
        std::printf("%-*s %-*s %10s %10s %14s\n", w, x.c_str(), w, y.c_str(), pValue(c.student.p).c_str(),
                    pValue(c.welch.p).c_str(), pValue(c.mann_whitney.p).c_str());
        csv.add(x, y, "", "student_t", c.student.t);
        csv.add(x, y, "", "student_p", c.student.p);
        csv.add(x, y, "", "welch_t", c.welch.t);
        csv.add(x, y, "", "welch_df", c.welch.df);
        csv.add(x, y, "", "welch_p", c.welch.p);
        csv.add(x, y, "", "mann_whitney_u", c.mann_whitney.u);
        csv.add(x, y, "", "mann_whitney_p", c.mann_whitney.p);
      }
  }
  if (!o.csv.empty()) {
    writeFileAtomically(o.csv, csv.text);
    std::printf("\nwrote %s\n", o.csv.c_str());
  }
  return 0;
}

}  // namespace tools
