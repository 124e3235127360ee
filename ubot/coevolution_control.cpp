// The inner search of co-evolution: OB-PSO on one configuration's fitness
// oracle, its particle 0 started on the parent's best genes.
#include <limits>
#include <mutex>
#include <nlohmann/json.hpp>

#include "search/file_io.hpp"
#include "search/hexfloat.hpp"
#include "search/run.hpp"
#include "ubot/coevolution.hpp"
#include "ubot/configuration_json.hpp"
#include "ubot/fitness_oracle.hpp"
#include "ubot/oracle_problem.hpp"
#include "ubot/robot.hpp"

namespace ubot {

ControlSearch psoControlSearch(const ModuleDescription& d, ControllerType controller, EpisodeSettings settings,
                               std::uint64_t seed, long particles, long generations, const std::string& engine) {
  return [d, controller, settings, seed, particles, generations, engine](const Configuration& c,
                                                                          const std::vector<double>& inherited,
                                                                          std::uint64_t id) {
    // Built from the file text: the robot simulated is the one its written
    // configuration file builds for ubot sim (and the file's checks run again).
    const Configuration parsed = parseConfiguration(d, configurationJson(d, c), c.name);
    Robot robot = buildRobot(d, parsed);
    std::shared_ptr<const EpisodeEngine> reference;
    {
      // A reference engine's model is built one at a time: its loader is not
      // known to be safe on several threads.
      static std::mutex building;
      const std::lock_guard lock(building);
      reference = makeEpisodeEngine(engine, robot, "--engine");
    }
    const FitnessOracle oracle(std::move(robot), controller, settings, std::move(reference));
    OracleProblem problem(oracle, 4);  // behaviour 4, the distance: OB-PSO searches on the objective alone
    search::Config config;
    config.algorithm = search::Algorithm::ob_pso;
    config.seed = seed;
    config.run = id;
    config.stream = search::fnv1a64("coevolve/inner");
    config.generations = static_cast<std::size_t>(generations);
    config.pso.particles = static_cast<std::size_t>(particles);
    search::SearchRun run(config, problem);
    if (!inherited.empty()) {
      nlohmann::json state = run.save();
      for (std::size_t g = 0; g < inherited.size(); ++g) state["swarm"]["position"][g] = search::toHexString(inherited[g]);
      run = search::SearchRun::restore(state, problem);
    }
    const std::vector<double> first(run.positions().begin(), run.positions().begin() + oracle.geneCount());
    run.runToEnd();
    ControlResult out;
    out.episodes = static_cast<std::uint64_t>(particles) * static_cast<std::uint64_t>(generations);
    if (run.best().empty() || run.best().failed) {
      out.genes = first;
      out.distance = -std::numeric_limits<double>::infinity();
    } else {
      out.genes = run.best().genes;
      out.distance = run.best().objective;
    }
    return out;
  };
}

}  // namespace ubot
