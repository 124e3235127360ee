#include "search/random.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace ubot::search {

Rng::Rng(std::uint64_t seed, std::uint64_t run, std::uint64_t stream) {
  const auto lo = [](std::uint64_t v) { return static_cast<std::uint32_t>(v & 0xffffffffu); };
  const auto hi = [](std::uint64_t v) { return static_cast<std::uint32_t>(v >> 32); };
  if (stream == 0) {
    std::seed_seq seq{lo(seed), hi(seed), lo(run), hi(run)};
    engine_.seed(seq);
  } else {
    std::seed_seq seq{lo(seed), hi(seed), lo(run), hi(run), lo(stream), hi(stream)};
    engine_.seed(seq);
  }
}

double Rng::normal() {
  const double u1 = 1.0 - uniform01();  // (0, 1]: the logarithm stays finite
  const double u2 = uniform01();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

std::string Rng::state() const {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out << engine_;
  return out.str();
}

void Rng::restore(const std::string& state) {
  std::istringstream in(state);
  in.imbue(std::locale::classic());
  std::mt19937_64 engine;
  in >> engine;
  if (in.fail()) throw std::invalid_argument("rng: not a std::mt19937_64 state");
  engine_ = engine;
}

}  // namespace ubot::search
