#pragma once
// Episodes: a batch of robots of one configuration, each with its own genes,
// run from rest in the zero pose; the COG sampled every sample period.
#include <functional>
#include <vector>

#include "behaviour.hpp"
#include "controller.hpp"
#include "engine/batch_state.hpp"

namespace ubot {

struct EpisodeSettings {
  double seconds = 10.0;
  double sample_period = 1.0;
  // Threads the batch is meant to keep busy on its own: its blocks are
  // planned for that many (engine::planBlocks; stepped in lockstep with an
  // observer, else in slices). The results do not depend on it.
  int threads = 1;
};

struct EpisodeResult {
  std::vector<CogSample> cog;  // COG (x, y) at t = T, 2T, ..., relative to t = 0
  bool failed = false;         // diverged (NaN or runaway speed); frozen from then on
  double failed_time = -1;     // s
  double mean_contacts = 0;    // contact points per step
};

// Called after the start and after every step with the batch.
using StepObserver = std::function<void(const engine::BatchState&)>;

// Checks that genes holds count >= 1 rows of geneRanges(c, r).size() values,
// each row within its ranges (InputError naming the gene otherwise).
void checkGeneRows(const Controller& c, const Robot& r, const std::vector<double>& genes, int count);

// genes: count rows of geneRanges(c, r).size() values, row-major. The
// genes are checked (InputError on a bad one).
std::vector<EpisodeResult> runEpisodes(const Robot& r, const Controller& c, const std::vector<double>& genes,
                                       int count, const EpisodeSettings& s, const StepObserver& observe = {});

}  // namespace ubot
