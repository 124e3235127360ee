#pragma once
// `ubot report`: one self-contained HTML page of an evolution study
// (docs/report.md): convergence, generations to a threshold, final bests, the
// statistics of `ubot stats`, the results in behaviour space, and a 3-D
// replay of every run's best gait.
#include <cstddef>
#include <string>
#include <vector>

namespace ubot {

struct ReportOptions {
  std::vector<std::string> dirs;    // experiment directories (ubot evolve --out)
  double threshold = 3.0;           // m, for generations until reached
  int top = 20;                     // results per run in the diversity figure of the table
  std::size_t behaviour_points = 50;  // results per run in the behaviour-space plot
  // Colour the behaviour-space points by rule pattern: re-simulates each run's
  // best `pattern_top` results (about 0.1 s each), so off by default.
  bool patterns = false;
  std::size_t pattern_top = 10;
};

// The page's bytes (the same for the same inputs). InputError for an
// unreadable experiment, a bad threshold, or a missing JavaScript library.
std::string reportHtml(const ReportOptions& o);

}  // namespace ubot
