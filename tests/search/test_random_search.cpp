// Random search, the baseline of every comparison: each generation a fresh
// uniform sample of the box, whatever the objective says.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "search/random.hpp"
#include "search/run.hpp"
#include "test_problems.hpp"

namespace ubot::search {
namespace {

Config randomConfig(std::size_t particles, std::size_t generations, std::uint64_t run) {
  return testing::runConfig(Algorithm::random, 7, run, particles, generations);
}

std::vector<double> positionsEvaluated(SearchRun& run) {
  std::vector<double> all;
  while (!run.done()) {
    all.insert(all.end(), run.swarm().position.begin(), run.swarm().position.end());
    run.step();
  }
  return all;
}

TEST(RandomSearch, EveryGenerationIsTheNextUniformDrawsOfTheStream) {
  const std::vector<double> lower{-1.0, 0.0, 2.0}, upper{1.0, 5.0, 2.5};
  auto problem = testing::FunctionProblem(lower, upper, 0, [](std::span<const double> x) {
    return EvalResult{{}, -testing::sphere(x), false, {}};
  });
  const std::size_t particles = 4, generations = 6;
  SearchRun run(randomConfig(particles, generations, 3), problem);
  const std::vector<double> seen = positionsEvaluated(run);

  // Independently: the stream draws positions, then the initial velocities
  // (unused), then each later generation's positions.
  Rng rng(7, 3);
  std::vector<double> expected;
  const auto draw = [&] {
    for (std::size_t i = 0; i < particles; ++i)
      for (std::size_t j = 0; j < lower.size(); ++j) expected.push_back(rng.uniform(lower[j], upper[j]));
  };
  draw();
  for (std::size_t k = 0; k < particles * lower.size(); ++k) (void)rng.uniform01();
  for (std::size_t g = 1; g < generations; ++g) draw();
  ASSERT_EQ(seen.size(), expected.size());
  for (std::size_t k = 0; k < seen.size(); ++k) EXPECT_EQ(seen[k], expected[k]) << k;
}

TEST(RandomSearch, WhereItLooksDoesNotDependOnTheObjective) {
  auto up = testing::makeProblem(2, 0.0, 1.0, 0, [](std::span<const double> x) {
    return EvalResult{{}, x[0] + x[1], false, {}};
  });
  auto down = testing::makeProblem(2, 0.0, 1.0, 0, [](std::span<const double> x) {
    return EvalResult{{}, -x[0] - x[1], false, {}};
  });
  SearchRun a(randomConfig(5, 8, 0), up), b(randomConfig(5, 8, 0), down);
  EXPECT_EQ(positionsEvaluated(a), positionsEvaluated(b));
}

// The best of N uniform samples of f(x) = x on [0, 1] is the maximum of N
// uniforms: 1 − max is Beta(1, N), mean 1/(N + 1), sd ≈ 1/(N + 1).
TEST(RandomSearch, BestOfNSamplesHasTheMaximumOfNUniformsMean) {
  const std::size_t particles = 10, generations = 5, n = particles * generations, runs = 400;
  auto problem = testing::makeProblem(1, 0.0, 1.0, 0, [](std::span<const double> x) {
    return EvalResult{{}, x[0], false, {}};
  });
  double gap = 0.0;
  for (std::size_t r = 0; r < runs; ++r) {
    SearchRun run(randomConfig(particles, generations, r), problem);
    run.runToEnd();
    ASSERT_EQ(run.history().back().evaluations, n);
    gap += 1.0 - run.best().objective;
  }
  gap /= static_cast<double>(runs);
  const double mean = 1.0 / static_cast<double>(n + 1);
  const double se = std::sqrt(static_cast<double>(n) / ((n + 1.0) * (n + 1.0) * (n + 2.0) * runs));
  EXPECT_NEAR(gap, mean, 4.0 * se);
}

TEST(RandomSearch, SamplesAreUniformInTheBox) {
  // Kolmogorov–Smirnov distance of 4,000 draws from U(2, 6): 1.63/√n is the
  // 1 % critical value.
  auto problem = testing::makeProblem(1, 2.0, 6.0, 0, [](std::span<const double> x) {
    return EvalResult{{}, x[0], false, {}};
  });
  SearchRun run(randomConfig(40, 100, 1), problem);
  std::vector<double> x = positionsEvaluated(run);
  std::sort(x.begin(), x.end());
  double d = 0.0;
  const double n = static_cast<double>(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double f = (x[i] - 2.0) / 4.0;
    d = std::max({d, std::abs(f - static_cast<double>(i) / n), std::abs(static_cast<double>(i + 1) / n - f)});
  }
  EXPECT_LT(d, 1.63 / std::sqrt(n));
}

}  // namespace
}  // namespace ubot::search
