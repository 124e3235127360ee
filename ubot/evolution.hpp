#pragma once
// `ubot evolve` as a library: an experiment started or resumed from its
// options, then evolved to the end (or until asked to stop), every generation
// saved (docs/experiments.md, "Experiments"). The command line and other programs
// call this; it prints nothing.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "search/experiment.hpp"
#include "ubot/evolve_experiment.hpp"

namespace ubot {

// The default of --pool-runs: the fewest runs whose swarms of `particles`
// fill whole SIMD blocks (20 particles in blocks of 8: 2 runs, 40 robots),
// at most 8 and at most `runs`; 1 if none does.
std::size_t fullBlockPool(long particles, long runs, engine::Precision precision = engine::Precision::Double);

class Evolution {
 public:
  // Resolves the options and opens the experiment: a new one in options.out
  // (experiment.json written) or the one in options.resume (checked against
  // the options given again). InputError for bad options or files. With a
  // share, only this rank's runs are opened and evolved (search::RunShare);
  // rank 0 alone may start an experiment, the others resume it afterwards.
  explicit Evolution(const EvolveOptions& options, search::RunShare share = {});
  ~Evolution();

  const Experiment& experiment() const { return experiment_; }
  const std::string& dir() const { return runner_->dir(); }
  bool resuming() const { return resuming_; }
  int threads() const { return threads_; }                 // oneTBB threads used by evolve()
  std::size_t concurrentRuns() const { return concurrent_; }
  std::size_t pooledRuns() const { return pool_; }  // runs per evaluated batch
  // Threads each batch's blocks are planned for (EpisodeSettings::threads):
  // the threads over the batches evaluated at once.
  int batchThreads() const { return batch_threads_; }
  std::size_t totalGenerations() const;                    // of the runs evolved here
  std::size_t generationsDone() const { return runner_->generationsDone(); }
  std::vector<search::RunOutcome> outcomes() const { return runner_->outcomes(); }
  const search::ExperimentRunner& runner() const { return *runner_; }
  search::ExperimentRunner& runner() { return *runner_; }

  // Evolves every unfinished run on threads() threads; returns when all are
  // done or hooks.stop_requested said so (every run's last generation saved).
  void evolve(const search::ExperimentHooks& hooks = {});

 private:
  Experiment experiment_;
  bool resuming_ = false;
  int threads_ = 1;
  std::size_t concurrent_ = 1;
  std::size_t pool_ = 1;
  int batch_threads_ = 1;
  std::unique_ptr<search::ExperimentRunner> runner_;
};

}  // namespace ubot
