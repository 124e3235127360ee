#include "search/stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace ubot::search::stats {
namespace {

void requireSize(std::span<const double> x, std::size_t minimum, const char* what) {
  if (x.size() < minimum)
    throw std::invalid_argument(std::string(what) + ": needs at least " + std::to_string(minimum) +
                                " values (got " + std::to_string(x.size()) + ")");
}

double variance(std::span<const double> x) {
  const double m = mean(x);
  double ss = 0.0;
  for (double v : x) ss += (v - m) * (v - m);
  return ss / static_cast<double>(x.size() - 1);
}

// Continued fraction for I_x(a, b) (modified Lentz; Numerical Recipes §6.4),
// converging fast for x < (a + 1)/(a + b + 2).
double betaContinuedFraction(double a, double b, double x) {
  constexpr int kMaxIterations = 10000;
  constexpr double kEpsilon = 1e-16;
  constexpr double kTiny = 1e-300;
  const double qab = a + b, qap = a + 1.0, qam = a - 1.0;
  double c = 1.0;
  double d = 1.0 - qab * x / qap;
  if (std::fabs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= kMaxIterations; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));  // even step
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));  // odd step
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::fabs(delta - 1.0) < kEpsilon) return h;
  }
  return h;  // not converged to 1e-16; still accurate far beyond test needs
}

}  // namespace

double mean(std::span<const double> x) {
  requireSize(x, 1, "mean");
  return std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
}

double sd(std::span<const double> x) {
  requireSize(x, 2, "sd");
  return std::sqrt(variance(x));
}

double median(std::span<const double> x) {
  requireSize(x, 1, "median");
  std::vector<double> s(x.begin(), x.end());
  std::sort(s.begin(), s.end());
  const std::size_t h = s.size() / 2;
  return s.size() % 2 == 1 ? s[h] : 0.5 * (s[h - 1] + s[h]);
}

double regularizedIncompleteBeta(double a, double b, double x) {
  if (!(a > 0.0) || !(b > 0.0) || !(x >= 0.0 && x <= 1.0))
    throw std::invalid_argument("regularized_incomplete_beta: needs a > 0, b > 0, 0 <= x <= 1");
  if (x == 0.0) return 0.0;
  if (x == 1.0) return 1.0;
  // Prefactor x^a (1−x)^b / (a B(a, b)), in logs to avoid overflow.
  const double log_front = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) +
                           b * std::log1p(-x);
  const double front = std::exp(log_front);
  if (x < (a + 1.0) / (a + b + 2.0)) return front * betaContinuedFraction(a, b, x) / a;
  return 1.0 - front * betaContinuedFraction(b, a, 1.0 - x) / b;  // I_x(a,b) = 1 − I_{1−x}(b,a)
}

double studentTTwoSidedP(double t, double df) {
  if (!(df > 0.0)) throw std::invalid_argument("student_t: df must be > 0");
  if (std::isnan(t)) return std::numeric_limits<double>::quiet_NaN();
  if (std::isinf(t)) return 0.0;
  // P(|T| >= |t|) = I_{df/(df+t²)}(df/2, 1/2)
  return regularizedIncompleteBeta(0.5 * df, 0.5, df / (df + t * t));
}

double studentTCdf(double t, double df) {
  const double tail = 0.5 * studentTTwoSidedP(t, df);
  return t < 0.0 ? tail : 1.0 - tail;
}

double normalCdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

namespace {

// t from a mean difference and its standard error; a zero standard error
// (both samples constant) gives t = 0 if the means agree and ±inf otherwise,
// rather than R's error, so identical replicate outcomes do not abort a report.
double tStatistic(double difference, double standard_error) {
  if (standard_error > 0.0) return difference / standard_error;
  if (difference == 0.0) return 0.0;
  return difference > 0.0 ? std::numeric_limits<double>::infinity()
                          : -std::numeric_limits<double>::infinity();
}

}  // namespace

TTest studentTTest(std::span<const double> x, std::span<const double> y) {
  requireSize(x, 2, "student_t_test x");
  requireSize(y, 2, "student_t_test y");
  const double nx = static_cast<double>(x.size()), ny = static_cast<double>(y.size());
  const double df = nx + ny - 2.0;
  const double pooled = ((nx - 1.0) * variance(x) + (ny - 1.0) * variance(y)) / df;
  const double t = tStatistic(mean(x) - mean(y), std::sqrt(pooled * (1.0 / nx + 1.0 / ny)));
  return {t, df, studentTTwoSidedP(t, df)};
}

TTest welchTTest(std::span<const double> x, std::span<const double> y) {
  requireSize(x, 2, "welch_t_test x");
  requireSize(y, 2, "welch_t_test y");
  const double nx = static_cast<double>(x.size()), ny = static_cast<double>(y.size());
  const double vx = variance(x) / nx, vy = variance(y) / ny;
  const double t = tStatistic(mean(x) - mean(y), std::sqrt(vx + vy));
  const double denominator = vx * vx / (nx - 1.0) + vy * vy / (ny - 1.0);
  // Both constant: df is 0/0; fall back to the pooled df (only the ±inf/0 t matters then).
  const double df = denominator > 0.0 ? (vx + vy) * (vx + vy) / denominator : nx + ny - 2.0;
  return {t, df, studentTTwoSidedP(t, df)};
}

MannWhitney mannWhitneyU(std::span<const double> x, std::span<const double> y, bool continuity) {
  requireSize(x, 1, "mann_whitney_u x");
  requireSize(y, 1, "mann_whitney_u y");
  const std::size_t nx = x.size(), ny = y.size(), n = nx + ny;
  std::vector<std::pair<double, bool>> pooled;  // (value, belongs to x)
  pooled.reserve(n);
  for (double v : x) pooled.push_back({v, true});
  for (double v : y) pooled.push_back({v, false});
  std::sort(pooled.begin(), pooled.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });

  // Average ranks over ties; accumulate Σ(t³ − t) for the variance correction.
  double rank_sum_x = 0.0, tie_term = 0.0;
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j < n && pooled[j].first == pooled[i].first) ++j;
    const double average_rank = 0.5 * static_cast<double>(i + 1 + j);  // ranks i+1 .. j
    for (std::size_t k = i; k < j; ++k)
      if (pooled[k].second) rank_sum_x += average_rank;
    const double t = static_cast<double>(j - i);
    tie_term += t * t * t - t;
    i = j;
  }

  const double dx = static_cast<double>(nx), dy = static_cast<double>(ny), dn = static_cast<double>(n);
  const double u = rank_sum_x - dx * (dx + 1.0) / 2.0;
  const double centred = u - dx * dy / 2.0;
  const double sigma = std::sqrt(dx * dy / 12.0 * ((dn + 1.0) - tie_term / (dn * (dn - 1.0))));
  if (!(sigma > 0.0)) return {u, 0.0, 1.0};  // every value tied: no evidence either way
  const double correction = continuity ? (centred > 0.0 ? 0.5 : centred < 0.0 ? -0.5 : 0.0) : 0.0;
  const double z = (centred - correction) / sigma;
  return {u, z, std::erfc(std::fabs(z) / std::sqrt(2.0))};
}

double fisherExactP(unsigned a, unsigned b, unsigned c, unsigned d) {
  const double row = a + b, col = a + c, n = static_cast<double>(a) + b + c + d;
  // log P(X = x) for X hypergeometric: x of the first row among the first column.
  const auto logP = [&](double x) {
    return std::lgamma(row + 1) - std::lgamma(x + 1) - std::lgamma(row - x + 1) + std::lgamma(n - row + 1) -
           std::lgamma(col - x + 1) - std::lgamma(n - row - col + x + 1) - std::lgamma(n + 1) +
           std::lgamma(col + 1) + std::lgamma(n - col + 1);
  };
  const double lo = std::max(0.0, col - (n - row)), hi = std::min(row, col);
  const double seen = logP(a);
  double p = 0.0;
  for (double x = lo; x <= hi; x += 1.0) {
    const double lp = logP(x);
    if (lp <= seen + 1e-7) p += std::exp(lp);
  }
  return std::min(1.0, p);
}

}  // namespace ubot::search::stats
