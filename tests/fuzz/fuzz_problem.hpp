#pragma once
// The problem behind the run-files harness and its seed corpus: 3 genes in
// [0, 1], the genes as behaviour (2 of them) and the sphere as objective.
#include <span>
#include <vector>

#include "search/problem.hpp"

namespace ubot::fuzz {

class FuzzProblem : public search::Problem {
 public:
  FuzzProblem() : Problem({0, 0, 0}, {1, 1, 1}, 2) {}
  void evaluate(std::span<const double> genes, std::size_t n, std::span<search::EvalResult> out) override {
    for (std::size_t i = 0; i < n; ++i) {
      const double* x = genes.data() + 3 * i;
      out[i] = {{x[0], x[1]}, -(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]), false, {}};
    }
  }
};

// Separates the parts of one input: state JSON, generations CSV, archive CSV.
inline constexpr const char* kPartSeparator = "\n%%\n";

}  // namespace ubot::fuzz
