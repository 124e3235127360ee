#include "search/elite_grid.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace ubot::search {

EliteGrid::EliteGrid(const MapElitesParams& params)
    : grid_(params.grid), lower_(params.lower), upper_(params.upper), cells_(gridCells(params)) {}

double EliteGrid::coverage() const noexcept {
  return cells_ == 0 ? 0.0 : static_cast<double>(filled_.size()) / static_cast<double>(cells_);
}

std::size_t EliteGrid::cellOf(std::span<const double> behaviour) const {
  if (behaviour.size() != grid_.size())
    throw std::invalid_argument("EliteGrid: a behaviour of " + std::to_string(behaviour.size()) +
                                " values for a grid of " + std::to_string(grid_.size()) + " dimensions");
  std::size_t cell = 0;
  for (std::size_t d = 0; d < grid_.size(); ++d) {
    const double n = static_cast<double>(grid_[d]);
    const double t = std::floor((behaviour[d] - lower_[d]) / (upper_[d] - lower_[d]) * n);
    // Compared as doubles before the conversion, which is undefined out of
    // range (a NaN, which no admitted behaviour holds, lands in cell 0).
    const std::size_t c = !(t > 0.0) ? 0 : t >= n - 1.0 ? grid_[d] - 1 : static_cast<std::size_t>(t);
    cell = cell * grid_[d] + c;
  }
  return cell;
}

bool EliteGrid::offer(const Individual& ind) {
  if (ind.failed || ind.empty()) return false;
  const std::size_t cell = cellOf(ind.behaviour);
  const auto it = slot_.find(cell);
  if (it != slot_.end() && !(ind.objective > log_[elite_of_[it->second]].objective)) return false;
  if (it == slot_.end()) {
    slot_.emplace(cell, filled_.size());
    filled_.push_back(cell);
    elite_of_.push_back(log_.size());
  } else {
    elite_of_[it->second] = log_.size();
  }
  log_.push_back(ind);
  log_cells_.push_back(cell);
  return true;
}

double EliteGrid::qdScore(double offset) const {
  double sum = 0.0;
  for (std::size_t i = 0; i < filled_.size(); ++i) sum += elite(i).objective - offset;
  return sum;
}

std::vector<Individual> EliteGrid::byObjective() const {
  std::vector<Individual> out;
  out.reserve(filled_.size());
  for (std::size_t i = 0; i < filled_.size(); ++i) out.push_back(elite(i));
  std::stable_sort(out.begin(), out.end(),
                   [](const Individual& x, const Individual& y) { return x.objective > y.objective; });
  return out;
}

void EliteGrid::restore(std::vector<Individual> log) {
  log_.clear();
  log_cells_.clear();
  filled_.clear();
  elite_of_.clear();
  slot_.clear();
  for (std::size_t i = 0; i < log.size(); ++i) {
    const Individual& ind = log[i];
    const bool finite = std::isfinite(ind.objective) &&
                        std::all_of(ind.behaviour.begin(), ind.behaviour.end(), [](double b) { return std::isfinite(b); });
    if (ind.failed || ind.empty() || !finite || ind.behaviour.size() != grid_.size() || !offer(ind))
      throw std::invalid_argument("elite log: entry " + std::to_string(i) + " (id " + std::to_string(ind.id) +
                                  ") is not one this grid admits after the entries before it");
  }
}

}  // namespace ubot::search
