#pragma once
// `ubot bench --evolve`: the throughput of whole evolution runs (OB-PSO,
// every generation saved, as `ubot evolve` runs them) at one thread and at
// more, in a scratch directory removed afterwards (docs/performance.md).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ubot/evolve_experiment.hpp"

namespace bench {

struct EvolveBenchCase {
  ubot::EvolveOptions options;  // robot, controller, particles, generations, runs, seed, seconds, module
  std::vector<int> threads;     // thread counts to measure, in order (1 first for the ratio)
};

struct EvolveBenchRow {
  int threads = 1;
  std::size_t concurrent_runs = 1;
  std::size_t pooled_runs = 1;     // runs per evaluated batch
  double lanes_per_episode = 0;    // SIMD lanes stepped per episode: blocks are whole
  double wall_s = 0;
  double episodes_per_s = 0;
};

struct EvolveBench {
  long episodes = 0;  // per row: runs x generations x particles
  std::vector<EvolveBenchRow> rows;
};

// Runs the experiment once per thread count, each in a fresh scratch
// directory (options.out and options.threads are set here). InputError for
// bad options, as `ubot evolve` gives them.
EvolveBench runEvolveBench(const EvolveBenchCase& c);

std::string evolveBenchText(const EvolveBenchCase& c, const EvolveBench& b);
nlohmann::json evolveBenchJson(const EvolveBenchCase& c, const EvolveBench& b);

}  // namespace bench
