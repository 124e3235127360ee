#include "named_oracle.hpp"

#include <utility>

#include "catalogue.hpp"
#include "precision.hpp"

namespace ubot {

FitnessOracle makeOracle(const OracleChoice& choice) {
  const ModuleDescription d =
      loadModuleDescription(choice.module_file.empty() ? defaultModuleFile() : choice.module_file);
  const double seconds = checkedEpisodeSeconds(choice.seconds, d.episode_seconds, "seconds");
  Robot robot = buildNamedRobot(d, choice.robot);
  robot.model.options.precision = parsePrecision(choice.precision);
  const Controller c = choice.controller.empty() ? robot.config.controller : parseController(choice.controller);
  std::shared_ptr<const EpisodeEngine> engine = makeEpisodeEngine(choice.engine, robot);
  return FitnessOracle(std::move(robot), c, {seconds, d.sample_period}, std::move(engine));
}

}  // namespace ubot
