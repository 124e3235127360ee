#pragma once
// ubot evolve: 30-run experiments of the PSO family on a robot, resumable
// after a crash; ubot stats: compares their results (docs/search.md).
#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace tools {

// The values as given; -1 or "" where the default depends on the robot, the
// module file or the algorithm (resolveExperiment fills them in).
struct EvolveOptions {
  std::string robot = "worm-8";
  std::string controller;  // "": the robot's own
  std::string algorithm;
  int behaviour = 1;
  long particles = 20;
  long generations = 500;
  long runs = 30;
  std::uint64_t seed = 1;
  long k = -1;                    // bsb-pso, hybrid; -1: the search default (15)
  double radius = -1;             // spso; < 0: the search default (0.1)
  long novelty_generations = -1;  // hybrid; -1: half the generations
  double seconds = -1;            // < 0: the module file's episode length
  std::string module_file;        // "": the default module file
  std::string out;
  std::string resume;
  int threads = 0;          // 0: every core
  int concurrent_runs = 0;  // 0: as many as threads
  CLI::App* command = nullptr;  // to tell which options were given
};

void addEvolveCommand(CLI::App& app, EvolveOptions& o);
// 0 when every run finished, 130 after SIGINT (143 after SIGTERM), with the
// current generation of every run saved.
int runEvolve(const EvolveOptions& o);

struct StatsOptions {
  std::vector<std::string> dirs;
  double threshold = 3.0;  // m
  int top = 20;            // results per run in the diversity figure
  std::string csv;
};

void addStatsCommand(CLI::App& app, StatsOptions& o);
int runStats(const StatsOptions& o);

}  // namespace tools
