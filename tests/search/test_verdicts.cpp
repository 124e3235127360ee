// Every row of the verdict rules (docs/reproduction.md), on samples whose
// tests come out on the side of the row's boundary that it needs.
#include <gtest/gtest.h>

#include <optional>
#include <vector>

#include "search/verdicts.hpp"

namespace ubot::search {
namespace {

const PaperScale kPaper{30, 500};

std::vector<double> around(double centre, std::size_t n) {
  std::vector<double> x;
  for (std::size_t i = 0; i < n; ++i) x.push_back(centre + 0.1 * (static_cast<double>(i % 5) - 2.0));
  return x;
}

TEST(Verdicts, BetterNeedsTheDirectionAndTheLevel) {
  EXPECT_EQ(decideBetter(around(5.0, 10), around(4.0, 10), 0.01, kPaper).verdict, Verdict::reproduced);
  // Behind, even by little and with few runs: against the claim.
  EXPECT_EQ(decideBetter(around(4.0, 10), around(4.01, 10), 0.01, kPaper).verdict, Verdict::not_reproduced);
  // Ahead but not significant: open below the paper's 30 runs, refuted at it.
  const Decision few = decideBetter(around(4.05, 10), around(4.0, 10), 0.01, kPaper);
  EXPECT_EQ(few.verdict, Verdict::inconclusive);
  EXPECT_GT(few.p, 0.01);
  EXPECT_EQ(decideBetter(around(4.02, 30), around(4.0, 30), 0.01, kPaper).verdict, Verdict::not_reproduced);
  // Significant at 0.05, not at 0.01.
  const std::vector<double> a{4.3, 4.0, 4.4, 4.1, 4.2, 4.5, 3.9, 4.2}, b{4.0, 3.9, 4.1, 4.2, 3.8, 4.0, 4.1, 3.9};
  const Decision mid = decideBetter(a, b, 0.01, kPaper);
  ASSERT_GT(mid.p, 0.01);
  ASSERT_LT(mid.p, 0.05);
  EXPECT_EQ(mid.verdict, Verdict::inconclusive);
  EXPECT_EQ(decideBetter(a, b, 0.05, kPaper).verdict, Verdict::reproduced);
  EXPECT_EQ(decideBetter(std::vector<double>{1.0}, b, 0.05, kPaper).verdict, Verdict::inconclusive);
}

TEST(Verdicts, NoAdvantageIsRefutedOnlyByASignificantLead) {
  EXPECT_EQ(decideNoAdvantage(around(4.0, 10), around(4.0, 10)).verdict, Verdict::reproduced);
  EXPECT_EQ(decideNoAdvantage(around(3.0, 10), around(4.0, 10)).verdict, Verdict::reproduced);  // worse: no advantage
  EXPECT_EQ(decideNoAdvantage(around(5.0, 10), around(4.0, 10)).verdict, Verdict::not_reproduced);
}

TEST(Verdicts, NoDifferenceIsRefutedByADifferenceEitherWay) {
  EXPECT_EQ(decideNoDifference(around(4.0, 10), around(4.02, 10)).verdict, Verdict::reproduced);
  EXPECT_EQ(decideNoDifference(around(3.0, 10), around(4.0, 10)).verdict, Verdict::not_reproduced);
  EXPECT_EQ(decideNoDifference(around(5.0, 10), around(4.0, 10)).verdict, Verdict::not_reproduced);
}

TEST(Verdicts, SoonerComparesRanksWithTheCensoredRunsLast) {
  using R = std::vector<std::optional<std::size_t>>;
  const R fast{3, 5, 4, 6, 2, 7, 5, 3, 4, 6}, never(10, std::nullopt);
  EXPECT_EQ(decideSooner(fast, never, 100, kPaper).verdict, Verdict::reproduced);
  EXPECT_EQ(decideSooner(never, fast, 100, kPaper).verdict, Verdict::not_reproduced);
  // Equal samples: not sooner.
  EXPECT_EQ(decideSooner(fast, fast, 100, kPaper).verdict, Verdict::not_reproduced);
  // A little sooner, not significant: open at 100 generations.
  const R slightly{3, 5, 4, 6, 2, 7, 5, 3, 4, 5};
  EXPECT_EQ(decideSooner(slightly, fast, 100, kPaper).verdict, Verdict::inconclusive);
}

TEST(Verdicts, ReachComparesAMeanOnlyWhenItIsKnownOrBoundedFarAway) {
  using R = std::vector<std::optional<std::size_t>>;
  const R all{140, 150, 160, 145, 155};  // mean 150
  EXPECT_EQ(decideReach(all, 500, 147, false).verdict, Verdict::reproduced);
  EXPECT_EQ(decideReach(all, 500, 400, false).verdict, Verdict::not_reproduced);  // 150 < 400 / 2
  EXPECT_EQ(decideReach(all, 500, 60, false).verdict, Verdict::not_reproduced);   // 150 > 2 × 60
  // Censored: the lower bound (3×100 + 2×10)/5 = 64 decides only if above 2m.
  const R some{10, 10, std::nullopt, std::nullopt, std::nullopt};
  EXPECT_EQ(decideReach(some, 100, 147, false).verdict, Verdict::inconclusive);
  EXPECT_EQ(decideReach(some, 100, 30, false).verdict, Verdict::not_reproduced);
  // "More than 500": every run at 2 to 5 generations refutes it at any budget.
  const R quick{2, 3, 5, 4, 2};
  EXPECT_EQ(decideReach(quick, 100, 500, true).verdict, Verdict::not_reproduced);
  EXPECT_EQ(decideReach(some, 100, 500, true).verdict, Verdict::inconclusive);
  EXPECT_EQ(decideReach(R(5, std::nullopt), 600, 500, true).verdict, Verdict::reproduced);
}

TEST(Verdicts, MoreRunsUsesFishersExactTest) {
  // The paper's own Table 3: 11/30 against 1/30 (p = 0.0025) and 4/30 (p = 0.072).
  const Decision pso = decideMoreRuns(11, 30, 1, 30, kPaper);
  EXPECT_EQ(pso.verdict, Verdict::reproduced);
  EXPECT_NEAR(pso.p, 0.0024658610, 1e-9);
  EXPECT_EQ(decideMoreRuns(11, 30, 4, 30, kPaper).verdict, Verdict::not_reproduced);
  EXPECT_EQ(decideMoreRuns(4, 10, 1, 10, kPaper).verdict, Verdict::inconclusive);
  EXPECT_EQ(decideMoreRuns(0, 10, 8, 10, kPaper).verdict, Verdict::not_reproduced);
  // Fractions, not counts: 6 of 30 is more runs than 2 of 10 but the same share.
  EXPECT_EQ(decideMoreRuns(6, 30, 2, 10, kPaper).verdict, Verdict::not_reproduced);
}

TEST(Verdicts, RollingNeedsTenGaitsAndHalfOfThemOnBothCounts) {
  EXPECT_EQ(decideRolling(9, 9, 9).verdict, Verdict::inconclusive);
  EXPECT_EQ(decideRolling(10, 5, 5).verdict, Verdict::reproduced);
  EXPECT_EQ(decideRolling(10, 4, 10).verdict, Verdict::not_reproduced);
  EXPECT_EQ(decideRolling(10, 10, 4).verdict, Verdict::not_reproduced);
}

}  // namespace
}  // namespace ubot::search
