#pragma once
// Closed-form test problems for the search tests (docs/search.md, "Test
// problems"). Minimisation problems report objective = −f so larger is better.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <span>
#include <vector>

#include "search/config.hpp"
#include "search/problem.hpp"

namespace ubot::search::testing {

// Evaluates each individual independently through f(genes) → EvalResult.
// `reverse` evaluates the batch back to front, to show the order is irrelevant.
template <class F>
class FunctionProblem : public Problem {
 public:
  FunctionProblem(std::vector<double> lower, std::vector<double> upper, std::size_t behaviour_dim,
                  F f, bool reverse = false)
      : Problem(std::move(lower), std::move(upper), behaviour_dim), f_(f), reverse_(reverse) {}

  void evaluate(std::span<const double> genes, std::size_t n, std::span<EvalResult> out) override {
    const std::size_t g = geneCount();
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = reverse_ ? n - 1 - k : k;
      out[i] = f_(genes.subspan(i * g, g));
    }
    ++batches;
  }

  std::size_t batches = 0;

 private:
  F f_;
  bool reverse_;
};

template <class F>
FunctionProblem<F> makeProblem(std::size_t genes, double lo, double hi, std::size_t behaviour_dim,
                                F f, bool reverse = false) {
  return FunctionProblem<F>(std::vector<double>(genes, lo), std::vector<double>(genes, hi),
                            behaviour_dim, f, reverse);
}

// Behaviour = the genes themselves (so sparseness is measurable everywhere).
inline EvalResult withGeneBehaviour(std::span<const double> x, double objective) {
  return EvalResult{std::vector<double>(x.begin(), x.end()), objective, false, {}};
}

inline double sphere(std::span<const double> x) {
  double s = 0.0;
  for (double v : x) s += v * v;
  return s;
}

inline double rastrigin(std::span<const double> x) {
  double s = 10.0 * static_cast<double>(x.size());
  for (double v : x) s += v * v - 10.0 * std::cos(2.0 * std::numbers::pi * v);
  return s;
}

// CEC2013 niching F4 (Himmelblau), maximised: 200 − (x²+y−11)² − (x+y²−7)²
// on [−6, 6]²; four global optima of height 200.
inline double himmelblau(std::span<const double> x) {
  const double a = x[0] * x[0] + x[1] - 11.0;
  const double b = x[0] + x[1] * x[1] - 7.0;
  return 200.0 - a * a - b * b;
}

// CEC2013 niching F2 ("equal maxima"), maximised: sin⁶(5πx) on [0, 1]; five
// global optima of height 1 at x = 0.1, 0.3, 0.5, 0.7, 0.9.
inline double equalMaxima(std::span<const double> x) {
  return std::pow(std::sin(5.0 * std::numbers::pi * x[0]), 6.0);
}

// CEC2013 peak counting (Li, Engelbrecht, Epitropakis 2013): take the
// candidates best first; one within `accuracy` of the optimum height that is
// farther than `niche_radius` from every optimum already counted is a new one.
inline std::size_t countGlobalOptima(const std::vector<std::vector<double>>& candidates,
                                       const std::vector<double>& heights, double optimum,
                                       double accuracy, double niche_radius) {
  std::vector<std::size_t> order(candidates.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return heights[a] > heights[b]; });
  std::vector<std::size_t> found;
  for (std::size_t i : order) {
    if (optimum - heights[i] > accuracy) continue;
    bool fresh = true;
    for (std::size_t f : found) {
      double d2 = 0.0;
      for (std::size_t j = 0; j < candidates[i].size(); ++j)
        d2 += (candidates[i][j] - candidates[f][j]) * (candidates[i][j] - candidates[f][j]);
      fresh = fresh && std::sqrt(d2) > niche_radius;
    }
    if (fresh) found.push_back(i);
  }
  return found.size();
}

// A run's configuration with the fields the tests vary; the rest default.
inline Config runConfig(Algorithm algorithm, std::uint64_t seed, std::uint64_t run, std::size_t particles,
                        std::size_t generations) {
  Config c;
  c.algorithm = algorithm;
  c.seed = seed;
  c.run = run;
  c.pso.particles = particles;
  c.generations = generations;
  return c;
}

}  // namespace ubot::search::testing
