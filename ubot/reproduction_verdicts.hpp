#pragma once
// The claims of a grid decided on the experiments in its directory, by the
// rules of docs/reproduction.md (search/verdicts.hpp), and written as
// verdicts.md (for people), verdicts.csv (one row per claim) and
// experiments.csv (one row per experiment).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "search/experiment_comparison.hpp"
#include "search/verdicts.hpp"
#include "ubot/pattern_census.hpp"
#include "ubot/reproduction_grid.hpp"

namespace ubot {

struct ExperimentResult {
  std::string name, dir;
  GridExperiment spec;
  search::ExperimentFigures figures;         // best distances, generations to the threshold, diversity
  std::optional<ExperimentPatterns> patterns;  // the top results' patterns, where a claim needs them
};

struct ClaimResult {
  GridClaim claim;
  search::Decision decision;
  std::string ours;      // our figures, as the paper's column gives its own
  std::string tests;     // Student, Welch and Mann–Whitney beside the deciding test
  std::string baseline;  // the operands against random search
};

struct FractionResult {
  RandomFraction spec;
  std::size_t samples = 0, above = 0, failed = 0;
  double fraction = 0;  // above / samples
  double seconds = 0;   // wall time of the episodes
};

struct VerdictReport {
  ReproductionGrid grid;
  std::string dir;
  std::vector<ExperimentResult> experiments;  // in the grid's order
  std::vector<ClaimResult> claims;
  std::vector<FractionResult> fractions;
};

// Reads every experiment of the grid back from dir/NAME (complete runs
// only), re-simulates the gaits the pattern and rolling claims need, samples
// the random controllers of random_fraction, and decides every claim.
VerdictReport decideClaims(const ReproductionGrid& grid, const std::string& dir);

std::string verdictsMarkdown(const VerdictReport& r);
std::string verdictsCsv(const VerdictReport& r);
std::string experimentsCsv(const VerdictReport& r);
// The three files in r.dir, written atomically.
void writeVerdicts(const VerdictReport& r);

// Bounded (not periodic) genes within `fraction` of their range's width of a bound.
int genesAtEdge(const std::vector<double>& genes, const std::vector<GeneRange>& ranges, double fraction = 0.02);

}  // namespace ubot
