#include "named_oracle.hpp"

#include <cstdio>
#include <utility>

#include "catalogue.hpp"

namespace ubot {
namespace {

std::string shortNumber(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);
  return text;
}

}  // namespace

FitnessOracle makeOracle(const OracleChoice& choice) {
  const ModuleDescription d =
      loadModuleDescription(choice.module_file.empty() ? defaultModuleFile() : choice.module_file);
  const double seconds = choice.seconds.value_or(d.episode_seconds);
  if (!(seconds > 0 && seconds <= kMaxEpisodeSeconds))
    throw InputError("seconds " + shortNumber(seconds) + (choice.seconds ? "" : " (the module file's)") +
                     ": allowed 0 < seconds <= " + shortNumber(kMaxEpisodeSeconds));
  Robot robot = buildNamedRobot(d, choice.robot);
  const ControllerType c = choice.controller.empty() ? robot.config.controller : parseController(choice.controller);
  return FitnessOracle(std::move(robot), c, {seconds, d.sample_period});
}

}  // namespace ubot
