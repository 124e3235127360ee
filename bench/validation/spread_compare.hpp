#pragma once
// Two runs of scenario 6 (or 4) on the same controllers, compared (`ubot crosscheck
// --compare A B`): the same column in another world or engine (a module file
// changed, another reference), with paired-bootstrap intervals over the
// controllers both runs share (docs/divergence.md, "Without box–box contacts").
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "spread.hpp"

namespace validation {

// A scenario-6 report as `ubot crosscheck --scenarios 6 --json` writes it
// (its "spread" object), or a scenario-4 one ("gaits": its columns R dt/2,
// ours, ours dt/2). Throws ubot::InputError naming the file and field.
// With `origin`, also which run made it: its robot, controller and seed
// (the bootstrap's too).
struct ReportOrigin {
  std::string robot, controller;
  std::uint64_t seed = 1;
};
SpreadResult readSpreadReport(const std::string& path, ReportOrigin* origin = nullptr);

struct ColumnComparison {
  std::string name;
  double a = 0, b = 0;  // rho(this column, R) in A, in B (each against its own R)
  Interval a_minus_b;   // paired bootstrap 95 %
};

struct SpreadComparison {
  std::string a_reference, b_reference;
  int rows = 0;  // the controllers compared: the first `rows` of both
  // Every column named alike in both, R dt/2 and ours first.
  std::vector<ColumnComparison> columns;
  // G = rho(R dt/2, R) - rho(ours, R), the gap the goal asks ours to close.
  double gap_a = 0, gap_b = 0;
  Interval gap_a_minus_b;
  // The controllers whose "ours" distance is the same to the bit in A and B
  // (what changed between the runs never reached them: with box-box
  // contacts off, the gaits in which no box pair touched) and the others;
  // rho against R in each run, NaN for a subset of fewer than 2.
  struct Subset {
    int rows = 0;
    double half_a = 0, ours_a = 0, half_b = 0, ours_b = 0;  // rho(R dt/2, R), rho(ours, R)
  };
  Subset ours_unchanged, ours_changed;
  // The goal asked of ours, asked of B's reference in A's world:
  // rho(R of B, R of A) - rho(R dt/2 of A, R of A), and of A's ours beside it.
  double b_reference_goal = 0, ours_goal = 0;
  Interval b_reference_goal_interval, ours_goal_interval;
  Interval ours_minus_b_reference;  // rho(ours of A, R_A) - rho(R_B, R_A): their difference
  // rho(column of B, R of A): B as benched first, then B's columns.
  std::vector<std::pair<std::string, double>> b_against_a;
  int resamples = 0;
};

// Compares the first min(|A|, |B|) controllers; throws ubot::InputError when
// their genes differ (not the same controllers) or fewer than 2 are shared.
SpreadComparison compareSpreads(const SpreadResult& a, const SpreadResult& b, int resamples = kSpreadResamples,
                                std::uint64_t seed = 1);

std::string comparisonText(const SpreadComparison& c, const std::string& a_file, const std::string& b_file);
nlohmann::json comparisonJson(const SpreadComparison& c);

}  // namespace validation
