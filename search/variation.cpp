#include "search/variation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "search/swarm.hpp"

namespace ubot::search {
namespace {

// The difference b − a of a periodic gene, the shorter way round the range.
double periodicDifference(double a, double b, double range) {
  double d = std::fmod(b - a, range);
  if (d >= 0.5 * range) d -= range;
  if (d < -0.5 * range) d += range;
  return d;
}

std::size_t drawIndex(std::size_t count, Rng& rng) {
  // floor(u · count) < count for u < 1, but rounding can reach count.
  const auto i = static_cast<std::size_t>(rng.uniform01() * static_cast<double>(count));
  return std::min(i, count - 1);
}

}  // namespace

void isoLineChild(std::span<const double> x, std::span<const double> y, std::span<const double> lower,
                  std::span<const double> upper, const std::vector<bool>& periodic, const MapElitesParams& params,
                  Rng& rng, std::span<double> child) {
  const double line = params.line_sigma * rng.normal();
  for (std::size_t j = 0; j < child.size(); ++j) {
    const double range = upper[j] - lower[j];
    const bool wraps = !periodic.empty() && periodic[j];
    const double towards = wraps ? periodicDifference(x[j], y[j], range) : y[j] - x[j];
    const double z = x[j] + params.iso_sigma * range * rng.normal() + line * towards;
    child[j] = wraps ? wrapPeriodic(z, lower[j], upper[j]) : std::clamp(z, lower[j], upper[j]);
  }
}

void makeOffspring(const EliteGrid& grid, std::size_t n, std::span<const double> lower,
                   std::span<const double> upper, const std::vector<bool>& periodic, const MapElitesParams& params,
                   Rng& rng, std::span<double> out) {
  if (grid.filled() == 0) throw std::logic_error("make_offspring: the grid holds no elite");
  const std::size_t genes = lower.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Individual& x = grid.elite(drawIndex(grid.filled(), rng));
    const Individual& y = grid.elite(drawIndex(grid.filled(), rng));
    isoLineChild(x.genes, y.genes, lower, upper, periodic, params, rng, out.subspan(i * genes, genes));
  }
}

}  // namespace ubot::search
