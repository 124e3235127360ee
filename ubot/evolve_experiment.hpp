#pragma once
// A `ubot evolve` experiment: its options with every default filled in, what
// they resolve to (module file, robot, controller, episode, the search plan)
// and the fields it adds to experiment.json, which a resume checks the
// options against (docs/experiments.md).
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "search/experiment.hpp"
#include "ubot/fitness_oracle.hpp"

namespace ubot {

// The values as given; -1 or "" where the default depends on the robot, the
// module file or the algorithm (resolveExperiment fills them in). Errors name
// the options as the command line spells them (--particles ...).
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
  double radius = -1;             // spso; < 0: the search default (0: 0.1 × √genes)
  long novelty_generations = -1;  // hybrid; -1: half the generations
  std::string grid;               // map-elites: cells per dimension, "20x20"; "": 20 per dimension
  std::string grid_bounds;        // map-elites: the behaviour's bounds, "lo:hi,lo:hi" (required)
  double iso_sigma = -1;          // map-elites; < 0: the search default (0.01)
  double line_sigma = -1;         // map-elites; < 0: the search default (0.2)
  double seconds = -1;            // < 0: the module file's episode length
  std::string module_file;        // "": the default module file
  std::string precision = "double";  // the engine's lanes: double or float (ubot/precision.hpp)
  std::string engine = kOwnEngine;   // or a reference engine (ubot/episode_engine.hpp)
  // Not an option: set on resuming, the engine laws (episode keys such as
  // root_step, slip_onset, sliding_normal, landing) its record does not name, so that
  // it goes on with them off and the bits it began with.
  std::vector<std::string> laws_off;
  std::string out;                // a new experiment's directory
  std::string resume;             // or the directory of one to continue
  int threads = 0;                // 0: every core
  int concurrent_runs = 0;        // 0: as many as threads
  int pool_runs = 0;              // runs of the concurrent ones evaluated as one batch; 0: 1
  // Names of the options given explicitly (as experiment.json's "options"
  // keys: "particles", "seed", ...): with `resume`, each must agree with the
  // stored experiment, and `threads` or `concurrent_runs` given as 0 is refused.
  // A value named here is checked as given: -1 is then an error, not a default.
  std::vector<std::string> given;
};

struct Experiment {
  EvolveOptions options;    // resolved: no "" or -1 left but out/resume/threads
  std::string module_path;  // absolute
  std::string module_hash;  // FNV-1a 64 of the file's bytes, hex
  std::string robot_file;   // absolute; "" for a generated worm
  std::string robot_hash;
  std::unique_ptr<FitnessOracle> oracle;
  int behaviour = 1;
  search::ExperimentPlan plan;  // the search, the runs, the tables and experiment.json's ubot fields
};

// Checks every option (InputError naming it and the allowed values) and
// builds the robot, the oracle and the plan.
Experiment resolveExperiment(const EvolveOptions& given);

// The options keyed as experiment.json's "options" (the long option name
// without the dashes), and back.
nlohmann::json givenOptionsJson(const EvolveOptions& o);
EvolveOptions optionsFromJson(const nlohmann::json& options, const std::string& file);

// The options of a stored experiment record (experiment.json), with the root
// step it was evolved with: what re-simulates its gaits as they were.
EvolveOptions storedExperimentOptions(const nlohmann::json& record, const std::string& file);

// The experiment stored in given.resume, checked against the options given
// again; or a new one in given.out (created; it must not hold one yet).
Experiment experimentToResume(const EvolveOptions& given);
Experiment experimentToStart(const EvolveOptions& given);

}  // namespace ubot
