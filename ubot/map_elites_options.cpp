#include "ubot/map_elites_options.hpp"

#include <charconv>
#include <cmath>
#include <string_view>
#include <vector>

#include "search/input_error.hpp"

namespace ubot {
namespace {

[[noreturn]] void bad(const std::string& message) { throw InputError(message); }

std::vector<std::string_view> split(std::string_view text, char separator) {
  std::vector<std::string_view> parts;
  std::size_t from = 0;
  for (std::size_t at; (at = text.find(separator, from)) != std::string_view::npos; from = at + 1)
    parts.push_back(text.substr(from, at - from));
  parts.push_back(text.substr(from));
  return parts;
}

template <class T>
bool number(std::string_view text, T& out) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return !text.empty() && ec == std::errc() && end == text.data() + text.size();
}

std::string dimensions(std::size_t dim, int behaviour) {
  return "behaviour " + std::to_string(behaviour) + " has " + std::to_string(dim) + " dimension" +
         (dim == 1 ? "" : "s");
}

}  // namespace

void readGrid(const std::string& text, std::size_t dim, int behaviour, search::MapElitesParams& out) {
  out.grid.clear();
  if (text.empty()) {
    out.grid.assign(dim, kDefaultGridCells);
  } else {
    for (std::string_view part : split(text, 'x')) {
      std::size_t n = 0;
      if (!number(part, n) || n < 1 || n > search::kMaxCells)
        bad("--grid " + text + ": '" + std::string(part) + "' is not a count of cells 1 .. " +
            std::to_string(search::kMaxCells) + " (the form is N1xN2x..., one count per behaviour dimension)");
      out.grid.push_back(n);
    }
    if (out.grid.size() != dim)
      bad("--grid " + text + ": " + std::to_string(out.grid.size()) + " dimension(s), but " +
          dimensions(dim, behaviour) + "; give one count per dimension, e.g. --grid 20x20 for --behaviour 3");
  }
  std::size_t cells = 1;
  for (std::size_t n : out.grid) {
    if (n > search::kMaxCells / cells)
      bad("--grid " + (text.empty() ? gridText(out) + " (the default for " + dimensions(dim, behaviour) + ")" : text) +
          ": more than " + std::to_string(search::kMaxCells) +
          " cells in all; allowed at most that many (--behaviour 3, end position, or 4, distance, have 2 and 1 "
          "dimensions)");
    cells *= n;
  }
}

void readGridBounds(const std::string& text, std::size_t dim, int behaviour, search::MapElitesParams& out) {
  if (text.empty())
    bad("--grid-bounds is required for --algorithm map-elites: the behaviour's range per dimension as lo:hi,... "
        "(" + dimensions(dim, behaviour) + "; e.g. --grid-bounds -4:4,-4:4 for behaviour 3, the end position in m)");
  out.lower.clear();
  out.upper.clear();
  const std::vector<std::string_view> pairs = split(text, ',');
  if (pairs.size() != dim)
    bad("--grid-bounds " + text + ": " + std::to_string(pairs.size()) + " range(s), but " + dimensions(dim, behaviour) +
        "; give one lo:hi per dimension");
  for (std::string_view pair : pairs) {
    const std::vector<std::string_view> ends = split(pair, ':');
    double lo = 0, hi = 0;
    if (ends.size() != 2 || !number(ends[0], lo) || !number(ends[1], hi) || !std::isfinite(lo) || !std::isfinite(hi) ||
        !(lo < hi))
      bad("--grid-bounds " + text + ": '" + std::string(pair) + "' is not lo:hi with finite lo < hi");
    out.lower.push_back(lo);
    out.upper.push_back(hi);
  }
}

std::string gridText(const search::MapElitesParams& params) {
  std::string text;
  for (std::size_t n : params.grid) {
    if (!text.empty()) text += 'x';
    text += std::to_string(n);
  }
  return text;
}

}  // namespace ubot
