#pragma once
// MAP-Elites' archive: a grid over the behaviour space holding in each cell
// the best individual (by objective) whose behaviour fell in it.
//
// Cell of a behaviour b: per dimension d, c_d = floor((b_d − lo_d) / (hi_d −
// lo_d) · n_d) clamped to 0 .. n_d − 1 (outside the bounds: the edge cell);
// the cell index is row-major, the last dimension fastest. An offered
// individual becomes its cell's elite if the cell is empty or its objective
// is strictly higher (ties keep the elite); failed ones never enter.
//
// Every elite that ever entered is kept in arrival order (the log): the run
// saves it as an append-only table, and replaying it rebuilds the grid,
// including the order in which cells were first filled, which parent
// selection draws from.
#include <cstddef>
#include <map>
#include <span>
#include <vector>

#include "search/config.hpp"
#include "search/individual.hpp"

namespace ubot::search {

class EliteGrid {
 public:
  EliteGrid() = default;
  explicit EliteGrid(const MapElitesParams& params);  // params as validate() accepts them

  std::size_t dimensions() const noexcept { return grid_.size(); }
  std::size_t cells() const noexcept { return cells_; }
  std::size_t filled() const noexcept { return filled_.size(); }
  double coverage() const noexcept;  // filled / cells

  // behaviour.size() must equal dimensions().
  std::size_t cellOf(std::span<const double> behaviour) const;

  // Puts ind in its cell if it qualifies; returns whether it did.
  bool offer(const Individual& ind);

  // The elite of the i-th cell filled (0 .. filled() − 1, in first-fill order).
  const Individual& elite(std::size_t i) const { return log_[elite_of_[i]]; }
  std::size_t eliteCell(std::size_t i) const { return filled_[i]; }

  const std::vector<Individual>& log() const noexcept { return log_; }
  std::size_t logCell(std::size_t i) const { return log_cells_[i]; }

  // Σ (objective − offset) over the elites, summed in first-fill order.
  double qdScore(double offset) const;
  // The elites, best objective first (stable: ties in first-fill order).
  std::vector<Individual> byObjective() const;

  // Rebuilds the grid by offering the log's entries in order. Throws
  // std::invalid_argument if an entry failed, is not finite, has another
  // behaviour size, or does not enter its cell (a log this grid did not write).
  void restore(std::vector<Individual> log);

 private:
  std::vector<std::size_t> grid_;
  std::vector<double> lower_, upper_;
  std::size_t cells_ = 0;
  std::vector<Individual> log_;
  std::vector<std::size_t> log_cells_;  // per log entry, its cell
  std::vector<std::size_t> filled_;     // cells in first-fill order
  std::vector<std::size_t> elite_of_;   // per filled cell (same order), its elite's log index
  std::map<std::size_t, std::size_t> slot_;  // cell -> its index in filled_
};

}  // namespace ubot::search
