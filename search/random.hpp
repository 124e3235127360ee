#pragma once
// The one random stream of a run. std::mt19937_64 is fully specified by the
// standard (as is std::seed_seq), and uniform01 below converts its output
// without std::uniform_real_distribution (whose algorithm is left to the
// library), so a (seed, run, stream) gives the same numbers on every platform.
// The stream is consumed on one thread in a fixed order, so results never
// depend on thread count or on the order a Problem evaluates a batch.
#include <cstdint>
#include <random>
#include <string>

namespace ubot::search {

class Rng {
 public:
  // Seeded with std::seed_seq{seed_lo, seed_hi, run_lo, run_hi} (32-bit
  // words), and stream_lo, stream_hi after them unless stream is 0.
  Rng(std::uint64_t seed, std::uint64_t run, std::uint64_t stream = 0);

  // Uniform on [0, 1): the top 53 bits of one 64-bit draw.
  double uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  // Uniform on [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  // Standard normal, Box–Muller from two uniform01 draws: the cosine branch
  // only, so that the state stays the engine's alone (no cached second value).
  double normal();

  // The engine's full state as the standard's textual representation;
  // restore(state()) continues the stream exactly.
  std::string state() const;
  void restore(const std::string& state);

 private:
  std::mt19937_64 engine_;
};

}  // namespace ubot::search
