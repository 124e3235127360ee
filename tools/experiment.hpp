#pragma once
// An evolve experiment: the options with every default filled in, what they
// resolve to (module file, robot, controller, episode, search configuration),
// and its record experiment.json, which --resume checks the options against.
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "evolve_command.hpp"
#include "search/config.hpp"
#include "ubot/fitness_oracle.hpp"
#include "ubot/module_description.hpp"

namespace tools {

struct Experiment {
  EvolveOptions options;  // resolved: no "" or -1 left but out/resume/threads
  std::string module_path;  // absolute
  std::string module_hash;  // FNV-1a 64 of the file's bytes, hex
  std::string robot_file;   // absolute; "" for a generated worm
  std::string robot_hash;
  std::unique_ptr<ubot::FitnessOracle> oracle;
  int behaviour = 1;
  std::size_t behaviour_dim = 0;
  ubot::search::Config search;  // of run 0; run r has search.run = r

  ubot::search::Config runConfig(std::size_t run) const;
  std::size_t totalGenerations() const;
};

// Checks every option (InputError naming it and the allowed values) and
// builds the robot and the oracle.
Experiment resolveExperiment(const EvolveOptions& given);

// experiment.json: format, ubot version, options, robot, controller, genes,
// module file, episode, behaviour, objective, search configuration, and per
// run its seeds and files. Nothing that depends on the machine or the clock,
// so a resumed experiment and an uninterrupted one write the same bytes.
nlohmann::json experimentJson(const Experiment& e);

// The options as given on the command line, keyed as experiment.json's
// "options" (the long option name without the dashes).
nlohmann::json givenOptionsJson(const EvolveOptions& o);
// The resolved options stored in experiment.json back as options.
EvolveOptions optionsFromJson(const nlohmann::json& options, const std::string& file);

inline constexpr const char* kExperimentFormat = "ubot-evolve-experiment";
inline constexpr int kExperimentVersion = 1;

std::string fnv1a64Hex(const std::string& bytes);
// The file's bytes; InputError naming `what` and the path when unreadable.
std::string readWholeFile(const std::string& path, const std::string& what);

}  // namespace tools
