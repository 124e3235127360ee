#pragma once
// An experiment: replicate runs of one search configuration on one problem,
// run r seeded from (seed, r), every run saved after every generation in its
// directory so that a killed experiment resumes with the same bits
// (docs/experiments.md, "Experiments"). Generic: the problem comes from a factory
// and describes itself in experiment.json through `description`.
#include <cstddef>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "search/config.hpp"
#include "search/problem.hpp"
#include "search/run.hpp"
#include "search/run_files.hpp"

namespace ubot::search {

inline constexpr const char* kExperimentFormat = "ubot-evolve-experiment";
inline constexpr int kExperimentVersion = 3;  // 2: streams, descriptors, best ever; 3: the archive table

struct ExperimentPlan {
  Config search;        // run 0's; run r has search.run = r
  std::size_t runs = 1;
  TableLayout layout;   // the result tables' gene and behaviour columns
  // The problem's own fields of experiment.json (what it is, its options and
  // input files); the generic fields below are added to them.
  nlohmann::json description = nlohmann::json::object();

  Config runConfig(std::size_t run) const;
  std::size_t totalGenerations() const { return ::ubot::search::totalGenerations(search); }
};

// experiment.json: the description plus format, version, search (the
// configuration), generations_per_run and per run its seed and files.
// Nothing that depends on the machine or the clock, so a resumed experiment
// and an uninterrupted one write the same bytes.
nlohmann::json experimentRecord(const ExperimentPlan& plan);

// Creates dir (it must not hold an experiment yet) and writes experiment.json.
void createExperimentDirectory(const std::string& dir, const ExperimentPlan& plan);
// The experiment.json stored in dir, checked to be one of ours.
nlohmann::json readExperimentRecord(const std::string& dir);
// InputError unless `stored` equals experimentRecord(plan) field by field
// (an input file changed since, or another program wrote it).
void checkRecordMatches(const nlohmann::json& stored, const ExperimentPlan& plan, const std::string& file);

using ProblemFactory = std::function<std::unique_ptr<Problem>()>;

struct ExperimentHooks {
  // After run `run` saved a generation; may be called from several threads at once.
  std::function<void(std::size_t run, double best_objective)> generation_saved;
  // Polled between generations: true stops every run at its next save.
  std::function<bool()> stop_requested;
};

struct RunOutcome {
  std::size_t generations = 0;  // completed
  bool done = false;
  std::optional<double> best;   // best objective so far; none before the first generation
  bool here = true;             // evolved by this process (RunShare); false: nothing known of it here
};

// Which runs this process evolves when several processes (MPI ranks) share
// experiments: run r of an experiment whose runs start at `offset` in the
// list of all runs (a grid's, in order) is rank (offset + r) mod ranks's.
// Every run has its own files, so no two ranks write the same file, and a
// run's bytes do not depend on which rank evolved it.
struct RunShare {
  std::size_t rank = 0, ranks = 1;
  std::size_t offset = 0;
  bool owns(std::size_t run) const { return (offset + run) % ranks == rank; }
};

class ExperimentRunner {
 public:
  enum class Mode { start, resume };
  // Opens every run of the plan in dir that `share` gives this process, dir
  // made by createExperimentDirectory (start) or holding a matching
  // experiment.json (resume: those runs' stale temporaries removed, saved
  // states restored and their tables rewritten). The other runs are not
  // touched: they count as done here.
  ExperimentRunner(ExperimentPlan plan, std::string dir, const ProblemFactory& factory, Mode mode,
                   RunShare share = {});
  ~ExperimentRunner();
  ExperimentRunner(ExperimentRunner&&) noexcept;

  const ExperimentPlan& plan() const { return plan_; }
  const std::string& dir() const { return dir_; }
  std::size_t generationsDone() const;  // over the runs evolved here
  std::vector<RunOutcome> outcomes() const;
  bool owns(std::size_t r) const;
  const SearchRun& run(std::size_t r) const;  // a run evolved here

  // Evolves every unfinished run to its end, `concurrent` runs at a time on
  // the calling thread's oneTBB arena, each generation saved before the next.
  // Returns early, everything saved, when hooks.stop_requested says so; an
  // exception from a run stops the others and is rethrown.
  // With pool > 1, each worker evolves up to `pool` runs in lockstep, their
  // swarms evaluated as one batch (advanceRuns): fuller SIMD blocks and more
  // of them to share among threads. The problems of one experiment must then
  // be interchangeable (one factory's, stateless); the results are the same.
  void evolve(std::size_t concurrent, const ExperimentHooks& hooks = {}, std::size_t pool = 1);

  // Evaluates run r's next generation and saves it (r evolved here, not done).
  void advanceRun(std::size_t r);
  // The same for several runs at once: their positions in one evaluate call
  // of the first run's problem, then each run told its share and saved.
  void advanceRuns(std::span<const std::size_t> runs);
  bool runDone(std::size_t r) const;  // true for a run not evolved here

 private:
  struct Slot;
  ExperimentPlan plan_;
  std::string dir_;
  RunShare share_;
  std::vector<std::unique_ptr<Slot>> slots_;  // a slot without a run: another rank's
};

// Several experiments evolved as one pool of runs, so that every thread stays
// busy until the last run of the last experiment (`ubot reproduce`):
// `concurrent` workers, each taking the next unfinished (experiment, run) in
// order and evolving it to its end. The results are those of evolving each
// experiment alone. Returns early, everything saved, when stop_requested says
// so; an exception from a run stops the others and is rethrown.
struct PoolHooks {
  // May be called from several threads at once.
  std::function<void(std::size_t experiment, std::size_t run, double best_objective)> generation_saved;
  std::function<bool()> stop_requested;
};
// pool: as ExperimentRunner::evolve; a worker pools only runs of one experiment.
void evolveTogether(const std::vector<ExperimentRunner*>& experiments, std::size_t concurrent,
                    const PoolHooks& hooks = {}, std::size_t pool = 1);

}  // namespace ubot::search
