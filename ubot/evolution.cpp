#include "ubot/evolution.hpp"

#include <tbb/global_control.h>

#include <algorithm>
#include <stdexcept>
#include <thread>

#include "engine/batch_state.hpp"
#include "ubot/oracle_problem.hpp"

namespace ubot {
namespace {

[[noreturn]] void bad(const std::string& message) { throw InputError(message); }

bool wasGiven(const EvolveOptions& o, const std::string& name) {
  return std::find(o.given.begin(), o.given.end(), name) != o.given.end();
}

void checkParallelism(const EvolveOptions& o) {
  const long max_runs = static_cast<long>(search::kMaxRuns);
  if (o.threads < 0 || o.threads > 1024) bad("--threads " + std::to_string(o.threads) + ": allowed 1 .. 1024");
  if (o.concurrent_runs < 0 || o.concurrent_runs > max_runs)
    bad("--concurrent-runs " + std::to_string(o.concurrent_runs) + ": allowed 1 .. " + std::to_string(max_runs));
  if (wasGiven(o, "threads") && o.threads == 0) bad("--threads 0: allowed 1 .. 1024");
  if (wasGiven(o, "concurrent-runs") && o.concurrent_runs == 0)
    bad("--concurrent-runs 0: allowed 1 .. " + std::to_string(max_runs));
  if (o.pool_runs < 0 || o.pool_runs > max_runs || (wasGiven(o, "pool-runs") && o.pool_runs == 0))
    bad("--pool-runs " + std::to_string(o.pool_runs) + ": allowed 1 .. " + std::to_string(max_runs));
}

}  // namespace

std::size_t fullBlockPool(long particles, long runs, engine::Precision precision) {
  const long width = engine::BatchState::blockWidth(precision);
  for (long p = 1; p <= std::min(8L, runs); ++p)
    if (p * particles % width == 0) return static_cast<std::size_t>(p);
  return 1;
}

Evolution::Evolution(const EvolveOptions& options, search::RunShare share) {
  checkParallelism(options);
  resuming_ = !options.resume.empty();
  if (!resuming_ && share.rank != 0) throw std::logic_error("only rank 0 starts an experiment");
  experiment_ = resuming_ ? experimentToResume(options) : experimentToStart(options);
  threads_ = options.threads > 0 ? options.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // By default a pool of runs whose swarms fill whole blocks per thread: each
  // pool's batch then keeps mostly to its own thread, with no per-step join
  // across threads and no padding lane (docs/experiments.md, "Parallelism").
  // Idle threads still help the pools that are left.
  const std::size_t runs = experiment_.plan.runs;
  const std::size_t pool = options.pool_runs > 0 ? static_cast<std::size_t>(options.pool_runs)
                                                 : fullBlockPool(experiment_.options.particles, static_cast<long>(runs),
                                                                 experiment_.oracle->robot().model.options.precision);
  concurrent_ = std::min<std::size_t>(options.concurrent_runs > 0 ? static_cast<std::size_t>(options.concurrent_runs)
                                                                  : static_cast<std::size_t>(threads_) * pool,
                                      runs);
  pool_ = std::min(pool, concurrent_);
  const std::size_t batches = (concurrent_ + pool_ - 1) / pool_;
  batch_threads_ = std::max(1, threads_ / static_cast<int>(batches));
  experiment_.oracle->setBatchThreads(batch_threads_);
  const FitnessOracle& oracle = *experiment_.oracle;
  const int behaviour = experiment_.behaviour;
  runner_ = std::make_unique<search::ExperimentRunner>(
      experiment_.plan, resuming_ ? options.resume : options.out,
      [&oracle, behaviour] { return std::make_unique<OracleProblem>(oracle, behaviour); },
      resuming_ ? search::ExperimentRunner::Mode::resume : search::ExperimentRunner::Mode::start, share);
}

Evolution::~Evolution() = default;

std::size_t Evolution::totalGenerations() const {
  std::size_t here = 0;
  for (std::size_t r = 0; r < experiment_.plan.runs; ++r) here += runner_->owns(r) ? 1 : 0;
  return here * experiment_.plan.totalGenerations();
}

void Evolution::evolve(const search::ExperimentHooks& hooks) {
  const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads_));
  // concurrent_ runs at a time, in workers of pool_ runs whose swarms are one batch.
  runner_->evolve((concurrent_ + pool_ - 1) / pool_, hooks, pool_);
}

}  // namespace ubot
