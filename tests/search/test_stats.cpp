// Statistics against values from R (4.x) and closed forms.
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "search/stats.hpp"

namespace ubot::search::stats {
namespace {

// R's `sleep` data set: extra hours of sleep under two drugs.
const std::vector<double> kSleep1{0.7, -1.6, -0.2, -1.2, -0.1, 3.4, 3.7, 0.8, 0.0, 2.0};
const std::vector<double> kSleep2{1.9, 0.8, 1.1, 0.1, -0.1, 4.4, 5.5, 1.6, 4.6, 3.4};

TEST(Stats, MeanSdMedian) {
  const std::vector<double> x{2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0};
  EXPECT_DOUBLE_EQ(mean(x), 5.0);
  EXPECT_NEAR(sd(x), std::sqrt(32.0 / 7.0), 1e-14);
  EXPECT_DOUBLE_EQ(median(x), 4.5);
  EXPECT_DOUBLE_EQ(median(std::vector<double>{3.0, 1.0, 2.0}), 2.0);
  EXPECT_NEAR(mean(kSleep1), 0.75, 1e-14);
  EXPECT_NEAR(sd(kSleep1), 1.789010, 1e-6);  // R: sd(sleep$extra[1:10])
  EXPECT_THROW(sd(std::vector<double>{1.0}), std::invalid_argument);
  EXPECT_THROW(mean(std::vector<double>{}), std::invalid_argument);
}

TEST(Stats, IncompleteBetaClosedForms) {
  EXPECT_NEAR(regularizedIncompleteBeta(1.0, 1.0, 0.3), 0.3, 1e-14);        // uniform
  EXPECT_NEAR(regularizedIncompleteBeta(2.0, 1.0, 0.3), 0.09, 1e-14);       // x^a
  EXPECT_NEAR(regularizedIncompleteBeta(1.0, 3.0, 0.2), 1.0 - std::pow(0.8, 3.0), 1e-14);
  EXPECT_NEAR(regularizedIncompleteBeta(0.5, 0.5, 0.25), 2.0 / M_PI * std::asin(0.5), 1e-13);
  EXPECT_NEAR(regularizedIncompleteBeta(5.0, 7.0, 0.4) + regularizedIncompleteBeta(7.0, 5.0, 0.6),
              1.0, 1e-14);  // symmetry
  EXPECT_EQ(regularizedIncompleteBeta(2.0, 3.0, 0.0), 0.0);
  EXPECT_EQ(regularizedIncompleteBeta(2.0, 3.0, 1.0), 1.0);
  EXPECT_THROW(regularizedIncompleteBeta(0.0, 1.0, 0.5), std::invalid_argument);
}

TEST(Stats, StudentTDistribution) {
  EXPECT_NEAR(studentTTwoSidedP(2.0, 10.0), 0.07338803, 1e-8);  // R: 2*pt(-2, 10)
  EXPECT_NEAR(studentTTwoSidedP(1.0, 1.0), 0.5, 1e-14);         // Cauchy
  EXPECT_NEAR(studentTTwoSidedP(2.0, 2.0), 1.0 - 2.0 / std::sqrt(6.0), 1e-14);  // closed form, df 2
  EXPECT_NEAR(studentTTwoSidedP(-2.0, 10.0), studentTTwoSidedP(2.0, 10.0), 1e-15);
  EXPECT_NEAR(studentTTwoSidedP(2.228139, 10.0), 0.05, 1e-6);   // R: qt(0.975, 10)
  EXPECT_NEAR(studentTTwoSidedP(1.959964, 1e7), 0.05, 1e-6);    // → normal
  EXPECT_NEAR(studentTCdf(-2.0, 10.0), 0.03669402, 1e-8);         // R: pt(-2, 10)
  EXPECT_NEAR(studentTCdf(2.0, 10.0), 1.0 - 0.03669402, 1e-8);
  EXPECT_EQ(studentTTwoSidedP(0.0, 5.0), 1.0);
  EXPECT_NEAR(normalCdf(1.959964), 0.975, 1e-7);
}

TEST(Stats, StudentPooledTTestMatchesR) {
  // R: t.test(extra ~ group, data = sleep, var.equal = TRUE)
  //    t = -1.8608, df = 18, p-value = 0.07919
  const TTest r = studentTTest(kSleep1, kSleep2);
  EXPECT_NEAR(r.t, -1.860813, 1e-6);
  EXPECT_DOUBLE_EQ(r.df, 18.0);
  EXPECT_NEAR(r.p, 0.07918671, 1e-7);
}

TEST(Stats, WelchTTestMatchesR) {
  // R: t.test(extra ~ group, data = sleep)
  //    t = -1.8608, df = 17.776, p-value = 0.07939
  const TTest r = welchTTest(kSleep1, kSleep2);
  EXPECT_NEAR(r.t, -1.860813, 1e-6);
  EXPECT_NEAR(r.df, 17.77647, 1e-5);
  EXPECT_NEAR(r.p, 0.07939414, 1e-7);
}

TEST(Stats, TTestsOnConstantSamples) {
  const std::vector<double> ones{1.0, 1.0, 1.0}, twos{2.0, 2.0, 2.0};
  EXPECT_EQ(welchTTest(ones, ones).p, 1.0);
  EXPECT_EQ(welchTTest(ones, twos).p, 0.0);
  EXPECT_EQ(studentTTest(ones, twos).p, 0.0);
}

TEST(Stats, MannWhitneyWithTiesMatchesR) {
  // R: wilcox.test(extra ~ group, data = sleep, exact = FALSE)   (correct = TRUE)
  //    W = 25.5, p-value = 0.06933
  const MannWhitney r = mannWhitneyU(kSleep1, kSleep2);
  EXPECT_DOUBLE_EQ(r.u, 25.5);
  EXPECT_NEAR(r.p, 0.06932758, 1e-7);
  // correct = FALSE
  EXPECT_NEAR(mannWhitneyU(kSleep1, kSleep2, false).p, 0.06372225, 1e-7);
}

TEST(Stats, MannWhitneyHollanderWolfeMatchesR) {
  // R ?wilcox.test, Hollander & Wolfe (1973) p. 69:
  //   wilcox.test(x, y, alternative = "greater", exact = FALSE, correct = FALSE)
  //   W = 35, p-value = 0.1103 (one-sided; two-sided is twice that)
  const std::vector<double> x{0.80, 0.83, 1.89, 1.04, 1.45, 1.38, 1.91, 1.64, 0.73, 1.46};
  const std::vector<double> y{1.15, 0.88, 0.90, 0.74, 1.21};
  const MannWhitney plain = mannWhitneyU(x, y, false);
  EXPECT_DOUBLE_EQ(plain.u, 35.0);
  EXPECT_NEAR(plain.p / 2.0, 0.1103, 5e-5);
  EXPECT_NEAR(plain.p, 0.2206714, 1e-7);
  EXPECT_NEAR(mannWhitneyU(x, y, true).p, 0.2446236, 1e-7);  // correct = TRUE
  EXPECT_DOUBLE_EQ(mannWhitneyU(y, x).u, 50.0 - 35.0);  // U_y = n_x n_y − U_x
}

TEST(Stats, MannWhitneyAllTied) {
  const std::vector<double> x{1.0, 1.0}, y{1.0, 1.0, 1.0};
  EXPECT_EQ(mannWhitneyU(x, y).p, 1.0);
}

}  // namespace
}  // namespace ubot::search::stats

namespace ubot::search::stats {
namespace {

// Exact binomial coefficient for the small tables below.
double choose(unsigned n, unsigned k) {
  double c = 1.0;
  for (unsigned i = 1; i <= k; ++i) c = c * (n - k + i) / i;
  return c;
}

// The same test the slow way: every table with the margins, counted exactly.
double fisherByEnumeration(unsigned a, unsigned b, unsigned c, unsigned d) {
  const unsigned row = a + b, col = a + c, n = a + b + c + d;
  const auto p = [&](unsigned x) { return choose(row, x) * choose(n - row, col - x) / choose(n, col); };
  double sum = 0.0;
  for (unsigned x = col > n - row ? col - (n - row) : 0; x <= std::min(row, col); ++x)
    if (p(x) <= p(a) * (1 + 1e-7)) sum += p(x);
  return sum;
}

TEST(Stats, FisherExactMatchesR) {
  // ?fisher.test: TeaTasting, matrix(c(3, 1, 1, 3), 2): p = 34/70 = 0.4857.
  EXPECT_NEAR(fisherExactP(3, 1, 1, 3), 34.0 / 70.0, 1e-12);
  // Convictions, matrix(c(2, 10, 15, 3), 2): p-value = 0.0005367.
  EXPECT_NEAR(fisherExactP(2, 15, 10, 3), 0.0005367, 5e-8);
  // A table at the most likely margin split gives 1; an empty column too.
  EXPECT_DOUBLE_EQ(fisherExactP(5, 5, 5, 5), 1.0);
  EXPECT_DOUBLE_EQ(fisherExactP(0, 30, 0, 30), 1.0);
}

TEST(Stats, FisherExactAgreesWithEnumeration) {
  for (unsigned a = 0; a <= 12; a += 3)
    for (unsigned b = 0; b <= 12; b += 4)
      for (unsigned c = 0; c <= 12; c += 5)
        for (unsigned d = 1; d <= 13; d += 6)
          EXPECT_NEAR(fisherExactP(a, b, c, d), fisherByEnumeration(a, b, c, d), 1e-10) << a << b << c << d;
  // The paper's Table 3: 11/30 against 1/30 and 4/30 (docs/reproduction.md).
  EXPECT_NEAR(fisherExactP(11, 19, 1, 29), 0.0024658610, 1e-9);
  EXPECT_NEAR(fisherExactP(11, 19, 4, 26), 0.0716183701, 1e-9);
}

}  // namespace
}  // namespace ubot::search::stats
