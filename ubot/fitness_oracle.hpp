#pragma once
// The fitness oracle: what search and users call to evaluate controllers.
// One call runs a batch of episodes of one robot and controller type, each
// robot with its own genes, and returns one behaviour record per robot
// (docs/api.md).
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "behaviour.hpp"
#include "controller.hpp"
#include "episode.hpp"
#include "episode_engine.hpp"

namespace ubot {

struct BehaviourRecord {
  std::vector<CogSample> cog;  // COG (x, y) at t = 1, 2, ..., 10 s, relative to t = 0
  // The paper's behaviours 1-4 (eqs. 6-9) from cog: behaviours[k - 1] is behaviour k.
  std::vector<double> behaviours[4];
  double distance = 0;         // behaviour 4, the objective: metres walked in the episode
  bool failed = false;         // diverged (NaN or runaway speed): cog holds its last good state
  double failed_time = -1;     // s, when it failed
  double mean_contacts = 0;    // ground + box-box contact points per step
};

class FitnessOracle {
 public:
  // Checks that the controller fits the robot (InputError otherwise). engine:
  // nullptr for ours, or a reference engine made for this robot
  // (makeEpisodeEngine).
  FitnessOracle(Robot robot, Controller controller, EpisodeSettings settings,
                std::shared_ptr<const EpisodeEngine> engine = nullptr);

  const Robot& robot() const { return robot_; }
  const Controller& controller() const { return controller_; }
  const EpisodeSettings& settings() const { return settings_; }
  // Threads one evaluate() call's batch is planned for (EpisodeSettings::threads).
  void setBatchThreads(int threads) { settings_.threads = threads; }
  const std::vector<GeneRange>& geneRanges() const { return ranges_; }
  int geneCount() const { return static_cast<int>(ranges_.size()); }
  int samples() const;  // COG samples per episode
  std::string engineName() const { return engine_ ? engine_->name() : kOwnEngine; }

  // genes: count rows of geneCount() values, row-major; each gene within its
  // range (InputError naming the gene otherwise). Every robot's record is
  // bit-identical whatever count, its row and the other rows are, and
  // whatever the thread count. Safe to call from many threads at once: a call
  // shares nothing mutable with another. plan_threads: the threads this call
  // has to itself, to plan the batch for (EpisodeSettings::threads); 0 for
  // setBatchThreads' count.
  std::vector<BehaviourRecord> evaluate(std::span<const double> genes, int count, int plan_threads = 0) const;

 private:
  Robot robot_;
  Controller controller_;
  EpisodeSettings settings_;
  std::vector<GeneRange> ranges_;
  std::shared_ptr<const EpisodeEngine> engine_;
};

}  // namespace ubot
