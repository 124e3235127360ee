#pragma once
// Statistics for comparing search algorithms over replicate runs. Formulas in
// docs/experiments.md; every p-value is two-sided. Inputs with too few values throw
// std::invalid_argument.
#include <span>

namespace ubot::search::stats {

double mean(std::span<const double> x);
double sd(std::span<const double> x);      // sample standard deviation (n − 1), needs n >= 2
double median(std::span<const double> x);

// I_x(a, b), the regularised incomplete beta function; a, b > 0, 0 <= x <= 1.
double regularizedIncompleteBeta(double a, double b, double x);
// P(T <= t) for Student's t with df > 0 degrees of freedom (df need not be an integer).
double studentTCdf(double t, double df);
// P(|T| >= |t|).
double studentTTwoSidedP(double t, double df);
// P(Z <= z) for the standard normal.
double normalCdf(double z);

struct TTest {
  double t;
  double df;
  double p;  // two-sided
};
// Student's two-sample t-test with pooled variance (R: t.test(x, y, var.equal = TRUE)).
TTest studentTTest(std::span<const double> x, std::span<const double> y);
// Welch's t-test with Welch–Satterthwaite df (R: t.test(x, y)).
TTest welchTTest(std::span<const double> x, std::span<const double> y);

struct MannWhitney {
  double u;  // U of x: rank sum of x − n_x(n_x + 1)/2 (R's W)
  double z;
  double p;  // two-sided, normal approximation with tie correction
};
// Mann–Whitney U / Wilcoxon rank-sum test, normal approximation with tie
// correction and, if `continuity`, the ±0.5 continuity correction
// (R: wilcox.test(x, y, exact = FALSE, correct = continuity)).
MannWhitney mannWhitneyU(std::span<const double> x, std::span<const double> y,
                           bool continuity = true);

// Fisher's exact test of the 2 × 2 table [[a, b], [c, d]] (rows: two
// samples; columns: with and without a property), two-sided as R's
// fisher.test: the sum of the hypergeometric probabilities, margins fixed,
// of every table no more likely than the one seen (within a relative 1e-7).
// Its odds ratio is not computed.
double fisherExactP(unsigned a, unsigned b, unsigned c, unsigned d);

}  // namespace ubot::search::stats
