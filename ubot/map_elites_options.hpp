#pragma once
// `ubot evolve --algorithm map-elites`'s grid as the command line spells it:
// --grid 20x20 (cells per behaviour dimension) and --grid-bounds
// -1:1,-0.5:1.5 (the behaviour's bounds per dimension), read into the
// search's MapElitesParams. Errors are InputError naming the option, the
// value and what is allowed.
#include <cstddef>
#include <string>

#include "search/config.hpp"

namespace ubot {

// Cells per dimension when --grid is left out.
inline constexpr std::size_t kDefaultGridCells = 20;

// "N1xN2x...xND", D = behaviour_dim; "" gives kDefaultGridCells per dimension.
// `behaviour` names the behaviour in the messages.
void readGrid(const std::string& text, std::size_t behaviour_dim, int behaviour, search::MapElitesParams& out);
// "lo1:hi1,lo2:hi2,...", one pair per dimension, lo < hi, finite.
void readGridBounds(const std::string& text, std::size_t behaviour_dim, int behaviour, search::MapElitesParams& out);
// "20x20" for the grid of out.
std::string gridText(const search::MapElitesParams& params);

}  // namespace ubot
