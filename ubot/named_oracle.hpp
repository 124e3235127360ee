#pragma once
// A fitness oracle from names, as a person gives them: a robot by catalogue
// name or configuration file, a controller and a module file by name, and an
// episode length. The Python module builds its oracles this way.
#include <optional>
#include <string>

#include "fitness_oracle.hpp"

namespace ubot {

struct OracleChoice {
  std::string robot = "worm-8";       // catalogue name, worm-N or a configuration file (catalogue.hpp)
  std::string controller;             // "": the robot's own
  std::string module_file;            // "": defaultModuleFile()
  std::optional<double> seconds;      // episode length in s; none: the module file's
  std::string precision = "double";   // the engine's lanes: double or float (precision.hpp)
  std::string engine = kOwnEngine;    // or a registered reference engine (episode_engine.hpp)
};

// InputError naming the choice (robot, controller, module file, seconds, precision, engine) and
// what is allowed; seconds must be in (0, kMaxEpisodeSeconds].
FitnessOracle makeOracle(const OracleChoice& choice);

}  // namespace ubot
