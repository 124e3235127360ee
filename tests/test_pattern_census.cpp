// Distinct patterns per run compared between experiments: means and the
// Mann–Whitney U test against a hand computation (R: wilcox.test(c(0,1,2),
// c(3,4,5), exact = FALSE) gives W = 0, p = 0.08086).
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace ubot
