#pragma once
// MAP-Elites' variation: iso+line-DD (Vassiliades & Mouret 2018, "Discovering
// the elite hypervolume by leveraging interspecies correlation", GECCO).
// Two elites x and y drawn uniformly from the grid give the child
//   z_j = x_j + iso_sigma·r_j·N_j(0, 1) + line_sigma·N(0, 1)·(y_j − x_j)
// with r_j = upper_j − lower_j (so both sigmas are in normalised gene space),
// one N(0, 1) for the whole line term and one per gene for the isotropic one.
// A periodic gene takes the shorter way round, y_j − x_j wrapped into
// [−r_j/2, r_j/2), and its child wraps into its range; any other gene is
// clamped to its bounds. line_sigma = 0 is the isotropic Gaussian mutation
// of the original MAP-Elites.
#include <cstddef>
#include <span>
#include <vector>

#include "search/config.hpp"
#include "search/elite_grid.hpp"
#include "search/random.hpp"

namespace ubot::search {

// One child of x and y into child (all of geneCount values). Draws, in
// order: the line term's normal, then one normal per gene.
void isoLineChild(std::span<const double> x, std::span<const double> y, std::span<const double> lower,
                  std::span<const double> upper, const std::vector<bool>& periodic, const MapElitesParams& params,
                  Rng& rng, std::span<double> child);

// n children, row-major into out (n × genes values): for each, in order,
// parent x then parent y drawn uniformly among the filled cells (one
// uniform01 draw each; x and y may coincide), then isoLineChild. The grid
// must hold at least one elite.
void makeOffspring(const EliteGrid& grid, std::size_t n, std::span<const double> lower,
                   std::span<const double> upper, const std::vector<bool>& periodic, const MapElitesParams& params,
                   Rng& rng, std::span<double> out);

}  // namespace ubot::search
