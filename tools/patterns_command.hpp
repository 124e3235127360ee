#pragma once
// ubot patterns: the locomotion patterns found by each run of experiments
// written by ubot evolve (ubot/pattern_census.hpp does the work), and their
// clusters by motion features (ubot/pattern_clusters.hpp).
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace tools {

struct PatternsOptions {
  std::vector<std::string> dirs;
  int top = 20;  // results per run
  bool json = false;
  bool clusters = false;  // also cluster all classified results (ubot/pattern_clusters.hpp)
  int kmax = 8;           // largest k tried (ubot::kDefaultMaxClusters)
};

void addPatternsCommand(CLI::App& app, PatternsOptions& o);
int runPatterns(const PatternsOptions& o);

}  // namespace tools
