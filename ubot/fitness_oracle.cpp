#include "fitness_oracle.hpp"

#include <cmath>
#include <utility>

namespace ubot {

FitnessOracle::FitnessOracle(Robot robot, Controller controller, EpisodeSettings settings,
                             std::shared_ptr<const EpisodeEngine> engine)
    : robot_(std::move(robot)), controller_(controller), settings_(settings), engine_(std::move(engine)) {
  checkControllerFits(controller_, robot_);
  ranges_ = ubot::geneRanges(controller_, robot_);
}

int FitnessOracle::samples() const {
  return static_cast<int>(std::floor(settings_.seconds / settings_.sample_period + 1e-9));
}

std::vector<BehaviourRecord> FitnessOracle::evaluate(std::span<const double> genes, int count, int plan_threads) const {
  const std::vector<double> rows(genes.begin(), genes.end());
  EpisodeSettings settings = settings_;
  if (plan_threads > 0) settings.threads = plan_threads;
  std::vector<EpisodeResult> runs = engine_ ? engine_->run(robot_, controller_, rows, count, settings)
                                            : runEpisodes(robot_, controller_, rows, count, settings);
  std::vector<BehaviourRecord> out(runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    BehaviourRecord& r = out[i];
    r.cog = std::move(runs[i].cog);
    for (int k = 1; k <= 4; ++k) r.behaviours[k - 1] = behaviour(k, r.cog);
    r.distance = distance(r.cog);
    r.failed = runs[i].failed;
    r.failed_time = runs[i].failed_time;
    r.mean_contacts = runs[i].mean_contacts;
  }
  return out;
}

}  // namespace ubot
