#pragma once
// The grid file of `ubot reproduce`: the experiments of a study, the module
// variants they run on, and the paper's claims with the test that decides
// each (docs/grid-file.md).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "search/verdicts.hpp"
#include "ubot/evolve_experiment.hpp"

namespace ubot {

inline constexpr const char* kGridFormat = "ubot-reproduction-grid";
inline constexpr int kGridVersion = 1;

struct ModuleVariant {
  std::string name;
  std::string base;     // absolute path of the module file it starts from
  nlohmann::json set;   // dotted field -> value
};

struct GridExperiment {
  std::string name;
  EvolveOptions options;       // every field but out/resume/threads; module_file "" while module_variant is set
  std::string module_variant;  // "" or a ModuleVariant name
};

enum class ClaimTest { better, no_advantage, no_difference, sooner, reach, more_diverse, more_pattern_runs, rolling };
std::string claimTestName(ClaimTest t);

struct GridClaim {
  std::string id, source, statement, paper;
  ClaimTest test = ClaimTest::better;
  std::string a, b;                      // experiment names (b unused by reach)
  std::vector<std::string> experiments;  // rolling: whose runs' best results are looked at
  double alpha = 0.05;                   // better
  double paper_mean = 0;                 // reach: the paper's mean generations
  bool more_than = false;                // reach: the paper says "more than paper_mean"
  int more_than_patterns = 3;            // more_pattern_runs: runs with more than this many
  std::string baseline;                  // the random-search experiment it is read against ("" for none)
};

struct RandomFraction {
  std::string robot, controller, module_variant;
  std::size_t samples = 1000;
};

struct ReproductionGrid {
  std::string file;  // absolute
  std::string title;
  search::PaperScale paper;
  double threshold = 3.0;  // m: a useful gait (generations to reach it, rolling)
  int top = 20;            // results per run for diversity and patterns
  std::uint64_t seed = 1;
  std::vector<ModuleVariant> modules;
  std::vector<GridExperiment> experiments;
  std::vector<GridClaim> claims;
  std::vector<RandomFraction> random_fraction;
  // Claims left out by selectExperiments: an experiment they need was not selected.
  std::vector<std::string> claims_left_out;
};

// Reads and checks a grid file: every field, every name a claim uses, every
// experiment's options (resolved as `ubot evolve` would, so a bad robot or
// algorithm is named here, not hours later). InputError naming the file and
// the field. Runs, generations and particles above 0 replace the grid's.
struct GridScale {
  long runs = -1, generations = -1, particles = -1;
};
ReproductionGrid readGrid(const std::string& path, const GridScale& scale = {});

// An experiment's seed: the grid's seed plus the FNV-1a 64 hash of its name.
std::uint64_t experimentSeed(std::uint64_t grid_seed, const std::string& name);

// The module file text of a variant: its base with `set` applied, checked by
// reading it back as a module file (InputError naming the variant's field).
std::string moduleVariantText(const ModuleVariant& v, const std::string& grid_file);

// The grid cut to the experiments whose names match one of the shell
// patterns (fnmatch: "fig7-worm8-wave-*"), and the claims all of whose
// experiments are kept. InputError when a pattern matches nothing.
ReproductionGrid selectExperiments(ReproductionGrid grid, const std::vector<std::string>& patterns);

const GridExperiment& gridExperiment(const ReproductionGrid& g, const std::string& name);

}  // namespace ubot
