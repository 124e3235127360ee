#pragma once
// One run of a search, advanced a generation at a time. Its whole state can be
// saved to JSON and restored bit-exactly, so an experiment killed at any
// moment resumes from its last saved generation with identical results.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "search/config.hpp"
#include "search/elite_grid.hpp"
#include "search/individual.hpp"
#include "search/novelty_archive.hpp"
#include "search/problem.hpp"
#include "search/random.hpp"
#include "search/swarm.hpp"

namespace ubot::search {

// What one generation left behind.
struct GenerationRecord {
  std::size_t generation = 0;        // 0-based index of the generation just evaluated
  std::uint64_t evaluations = 0;     // total so far
  double best_objective = 0.0;       // best objective so far (−inf while all failed)
  std::size_t archive_size = 0;      // novelty archive entries, or MAP-Elites' log of elites
  double mean_sparseness = 0.0;      // over this generation's non-failed individuals; NaN if none
                                     // or the problem has no behaviour
  double threshold = 0.0;            // archive threshold after this generation (NaN if unused)
  std::size_t species = 0;           // SPSO: number of species; 0 otherwise
  std::size_t failed = 0;            // failed evaluations this generation
  // MAP-Elites only (the others' tables do not have them): cells filled,
  // filled / cells, and Σ (objective − qd_offset) over the elites.
  std::size_t filled = 0;
  double coverage = 0.0;
  double qd_score = 0.0;
};

class SearchRun {
 public:
  // Validates config against the problem (std::invalid_argument) and draws
  // the initial swarm (MAP-Elites: its first batch, uniform in the box, one
  // draw per gene, individual-major). The problem must outlive the run.
  SearchRun(const Config& config, Problem& problem);

  // What save() puts of the two lists that grow with the generations:
  // everything (whole), or for a caller that keeps them in files of its own
  // (an experiment's generations and archive tables) only the last
  // generation record and no archive entries (tail), so that the state's
  // size does not grow with the generations.
  enum class StateScope { whole, tail };
  nlohmann::json save(StateScope scope = StateScope::whole) const;
  // Rebuilds a run from save(). A tail state needs what it left out: the
  // first of `earlier` generation records and of `archived` entries (the
  // novelty archive's, or MAP-Elites' log of elites) are taken
  // (extra ones are ignored). Throws std::invalid_argument if the state is
  // malformed, was saved for a problem of another shape, or either list is
  // too short.
  static SearchRun restore(const nlohmann::json& state, Problem& problem,
                           std::span<const GenerationRecord> earlier = {},
                           std::span<const Individual> archived = {});

  bool done() const noexcept { return generation_ >= totalGenerations(config_); }
  // Evaluates the current positions (one Problem::evaluate call), updates
  // personal bests, archive, best and history, then moves the swarm
  // (MAP-Elites: offers the batch to the grid, then breeds the next batch).
  // Throws std::logic_error when done().
  void step();
  void runToEnd();
  // step() in two halves, for a caller that evaluates several runs' swarms
  // in one batch: the positions to evaluate (particles x genes, row-major),
  // then the rest of the step from their results (one per particle, in
  // order). step() is evaluate(positions()) then tell(...); the same bits.
  std::span<const double> positions() const noexcept { return swarm_.position; }
  std::size_t particles() const noexcept { return swarm_.size; }
  void tell(std::span<EvalResult> results);

  const Config& config() const noexcept { return config_; }
  std::size_t generation() const noexcept { return generation_; }  // generations completed
  bool noveltyPhase() const noexcept;  // is fitness sparseness in the next generation?
  const std::vector<GenerationRecord>& history() const noexcept { return history_; }
  const Individual& best() const noexcept { return best_; }  // by objective; empty() if none
  const NoveltyArchive& archive() const noexcept { return archive_; }
  std::vector<Individual> archiveByObjective() const { return archive_.byObjective(); }
  // MAP-Elites' grid (empty for the others).
  const EliteGrid& grid() const noexcept { return grid_; }
  // The swarm; MAP-Elites keeps only its positions (the next batch), no
  // velocities or personal bests.
  const Swarm& swarm() const noexcept { return swarm_; }
  // SPSO: the species seeds (particle indices, fittest first) of the last generation.
  const std::vector<std::size_t>& speciesSeeds() const noexcept { return species_seeds_; }

 private:
  struct Uninitialised {};
  SearchRun(Uninitialised, const Config& config, Problem& problem);

  std::vector<Individual> individualsFrom(std::span<EvalResult> results);
  void updatePbests(const std::vector<Individual>& current, const std::vector<double>& fitness);
  void startObjectivePhase();
  void breedNextBatch();
  // Velocities and personal bests: every algorithm but MAP-Elites.
  bool keepsSwarm() const noexcept { return config_.algorithm != Algorithm::map_elites; }

  Config config_;
  Problem* problem_;
  Rng rng_;
  Swarm swarm_;
  NoveltyArchive archive_;
  EliteGrid grid_;
  Individual best_;
  std::vector<std::size_t> species_seeds_;
  std::vector<GenerationRecord> history_;
  std::size_t generation_ = 0;
  std::uint64_t next_id_ = 1;
};

}  // namespace ubot::search
