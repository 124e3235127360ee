#pragma once
// `ubot reproduce` as a library: every experiment of a grid file started or
// resumed in its own folder of DIR, evolved as one pool of runs on every
// thread, then the claims decided (ubot/reproduction_verdicts.hpp). Prints
// nothing; the command line and other programs call it.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "search/experiment.hpp"
#include "ubot/evolution.hpp"
#include "ubot/reproduction_grid.hpp"

namespace ubot {

struct ReproduceOptions {
  std::string grid;  // the grid file
  std::string out;   // DIR: one folder per experiment, modules/, verdicts.md, verdicts.csv
  GridScale scale;   // runs, generations, particles replacing the grid's (> 0)
  int threads = 0;   // 0: every core
  int pool_runs = 0; // runs of one experiment evaluated as one batch; 0: ubot::fullBlockPool
  std::vector<std::string> only;  // run only these experiments (shell patterns); empty: all
  // The runs of this rank when several share the grid (offset ignored: the
  // grid's runs are counted in its order); rank 0 opens first and starts what
  // is not begun, the others after it.
  search::RunShare share;
};

class Reproduction {
 public:
  // Reads the grid (InputError naming its fields), writes DIR/grid.json (the
  // grid as given) and DIR/modules/NAME.json of each module variant, and opens
  // every experiment: a folder holding one is resumed (its options must agree),
  // else started.
  explicit Reproduction(const ReproduceOptions& options);
  ~Reproduction();

  const ReproductionGrid& grid() const { return grid_; }
  const std::string& dir() const { return dir_; }
  int threads() const { return threads_; }
  int poolRuns() const { return pool_runs_; }
  std::size_t experimentCount() const { return evolutions_.size(); }
  const Evolution& experiment(std::size_t i) const { return *evolutions_.at(i); }
  std::string experimentDir(std::size_t i) const;
  std::size_t totalGenerations() const;  // of every run of every experiment evolved here
  std::size_t generationsDone() const;
  std::size_t experimentsDone() const;   // with every run evolved here complete

  // Evolves every unfinished run of every experiment, threads() at a time;
  // returns when all are done or hooks.stop_requested said so (every run's
  // last generation saved).
  void evolve(const search::PoolHooks& hooks = {});

 private:
  ReproductionGrid grid_;
  std::string dir_;
  int threads_ = 1;
  int pool_runs_ = 1;
  std::vector<std::unique_ptr<Evolution>> evolutions_;
};

// DIR/modules/NAME.json, where a variant is written.
std::string moduleVariantPath(const std::string& dir, const std::string& variant);

}  // namespace ubot
