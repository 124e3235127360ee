#pragma once
// Progress of an experiment on stderr: on a terminal a bar redrawn in place
// with the best distance so far and an ETA; otherwise a plain line now and
// then, so logs stay readable. Safe to call from several runs at once.
#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>
#include <vector>

namespace tools {

class Progress {
 public:
  // total: generations of all runs; done: already completed (resumed) ones;
  // best: per run, the best objective of the generations already done.
  Progress(std::size_t total, std::size_t done, std::vector<double> best, std::string label = "evolve");

  void generationDone(std::size_t run, double best_objective);
  void finish();  // ends the bar's line
  // Text added to the line from now on (e.g. experiments complete); thread-safe.
  void note(std::string text);
  // What a generation of each run costs (e.g. robot-steps), for the ETA and
  // the bar when runs differ; `left`: the cost still to do. Unset: all equal.
  void weigh(std::vector<double> per_run, double left);
  void silence() { silent_ = true; }  // counts on, prints nothing (an MPI rank other than 0)

 private:
  std::string line(bool bar) const;

  std::mutex mutex_;
  const bool terminal_;
  bool silent_ = false;
  const std::size_t total_;
  const std::size_t done_at_start_;
  std::size_t done_;
  std::vector<double> best_;
  const std::string label_;
  std::string note_;
  std::vector<double> weight_;
  double weight_left_ = 0, weight_done_ = 0;
  const std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
};

std::string formatDuration(double seconds);  // "42 s", "3 min 05 s", "2 h 07 min"

}  // namespace tools
