#pragma once
// ubot stats: compares experiments written by ubot evolve
// (ubot/stats_report.hpp does the work).
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace tools {

struct StatsOptions {
  std::vector<std::string> dirs;
  double threshold = 3.0;  // m
  int top = 20;            // results per run in the diversity figure
  int space = 1;           // behaviour space of the diversity figure
  std::string csv;
  bool patterns = false;   // also count each run's rule patterns (re-simulates its top results)
};

void addStatsCommand(CLI::App& app, StatsOptions& o);
int runStats(const StatsOptions& o);

}  // namespace tools
