// Distinct patterns per run compared between experiments: means and the
// Mann–Whitney U test against a hand computation (R: wilcox.test(c(0,1,2),
// c(3,4,5), exact = FALSE) gives W = 0, p = 0.08086); the distances per class
// against hand-computed ones.
#include <gtest/gtest.h>

#include <cmath>

#include "ubot/pattern_census.hpp"

namespace ubot {
namespace {

ExperimentPatterns withCounts(std::vector<std::size_t> counts) {
  ExperimentPatterns e;
  for (std::size_t n : counts) {
    RunPatterns r;
    r.distinct.assign(n, Pattern::Other);
    e.runs.push_back(r);
  }
  return e;
}

TEST(PatternCensus, CountTestsMatchAHandComputation) {
  const std::vector<ExperimentPatterns> e = {withCounts({0, 1, 2}), withCounts({3, 4, 5}), withCounts({4})};
  const std::vector<PatternCountTest> t = patternCountTests(e);
  ASSERT_EQ(t.size(), 1u);  // the single-run experiment is left out
  EXPECT_EQ(t[0].a, 0u);
  EXPECT_EQ(t[0].b, 1u);
  EXPECT_DOUBLE_EQ(t[0].mean_a, 1.0);
  EXPECT_DOUBLE_EQ(t[0].mean_b, 4.0);
  EXPECT_DOUBLE_EQ(t[0].test.u, 0.0);
  // z = (0 - 4.5 + 0.5) / sqrt(3 * 3 * 7 / 12); p = 2 Phi(z)
  EXPECT_NEAR(t[0].test.p, 0.080856, 1e-5);
}

RunPatterns run(std::size_t id, std::vector<Pattern> classes, std::vector<double> distances) {
  RunPatterns r;
  r.run = id;
  r.results = std::move(classes);
  r.distances = std::move(distances);
  return r;
}

TEST(PatternCensus, DistancesPerClassOverExperiments) {
  const Pattern c = Pattern::Caterpillar, l = Pattern::RollingLoop;
  ExperimentPatterns a, b;
  a.runs = {run(0, {c, c, l}, {4.0, 3.0, 6.0}), run(1, {c}, {5.0})};
  b.runs = {run(4, {l, c}, {7.5, 2.0})};
  const std::vector<PatternDistance> d = patternDistances({a, b});
  ASSERT_EQ(d.size(), 2u);  // classes without results are left out, the rest in vocabulary order
  const PatternDistance &cat = d[0], &loop = d[1];
  EXPECT_EQ(cat.pattern, c);
  EXPECT_EQ(loop.pattern, l);
  EXPECT_EQ(cat.results, 4u);
  EXPECT_EQ(cat.runs, 3u);
  EXPECT_DOUBLE_EQ(cat.mean, 3.5);
  EXPECT_NEAR(cat.sd, std::sqrt(5.0 / 3.0), 1e-12);  // deviations ±0.5, ±1.5: squares sum to 5, n - 1 = 3
  EXPECT_DOUBLE_EQ(cat.max, 5.0);
  EXPECT_EQ(cat.max_experiment, 0u);
  EXPECT_EQ(cat.max_run, 1u);
  EXPECT_EQ(cat.max_rank, 1u);
  EXPECT_EQ(loop.results, 2u);
  EXPECT_EQ(loop.runs, 2u);
  EXPECT_DOUBLE_EQ(loop.mean, 6.75);
  EXPECT_DOUBLE_EQ(loop.max, 7.5);
  EXPECT_EQ(loop.max_experiment, 1u);
  EXPECT_EQ(loop.max_run, 4u);
  EXPECT_EQ(loop.max_rank, 1u);
  const std::vector<PatternDistance> one = patternDistances({b});
  for (const PatternDistance& x : one) EXPECT_EQ(x.sd, 0.0);  // one result each
}

}  // namespace
}  // namespace ubot
