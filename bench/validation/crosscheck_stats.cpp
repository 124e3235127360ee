#include "crosscheck_stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>

namespace validation {

namespace {
void checkPair(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size() || a.size() < 2)
    throw std::invalid_argument("agreement: need two lists of the same length >= 2");
}
}  // namespace

double pearson(const std::vector<double>& a, const std::vector<double>& b) {
  checkPair(a, b);
  const double n = static_cast<double>(a.size());
  const double ma = std::accumulate(a.begin(), a.end(), 0.0) / n;
  const double mb = std::accumulate(b.begin(), b.end(), 0.0) / n;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    sab += (a[k] - ma) * (b[k] - mb);
    saa += (a[k] - ma) * (a[k] - ma);
    sbb += (b[k] - mb) * (b[k] - mb);
  }
  if (saa == 0 || sbb == 0) return std::numeric_limits<double>::quiet_NaN();
  return sab / std::sqrt(saa * sbb);
}

std::vector<double> ranks(const std::vector<double>& x) {
  std::vector<std::size_t> order(x.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return x[i] < x[j]; });
  std::vector<double> r(x.size());
  for (std::size_t s = 0; s < order.size();) {
    std::size_t e = s;
    while (e + 1 < order.size() && x[order[e + 1]] == x[order[s]]) ++e;
    const double avg = 0.5 * static_cast<double>(s + e) + 1.0;  // ranks s+1 .. e+1
    for (std::size_t k = s; k <= e; ++k) r[order[k]] = avg;
    s = e + 1;
  }
  return r;
}

double spearman(const std::vector<double>& a, const std::vector<double>& b) {
  checkPair(a, b);
  return pearson(ranks(a), ranks(b));
}

double median(std::vector<double> x) {
  if (x.empty()) throw std::invalid_argument("median of no values");
  std::sort(x.begin(), x.end());
  const std::size_t n = x.size();
  return n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

Agreement agreement(const std::vector<double>& a, const std::vector<double>& b) {
  checkPair(a, b);
  Agreement g;
  g.n = static_cast<int>(a.size());
  g.pearson = pearson(a, b);
  g.spearman = spearman(a, b);
  std::vector<double> d(a.size());
  for (std::size_t k = 0; k < a.size(); ++k) d[k] = std::abs(a[k] - b[k]);
  g.median_abs_diff = median(d);
  g.max_abs_diff = *std::max_element(d.begin(), d.end());
  return g;
}

Interval spearmanDifference(const std::vector<double>& a, const std::vector<double>& b, const std::vector<double>& c,
                            const std::vector<double>& d, int resamples, std::uint64_t seed) {
  checkPair(a, b);
  checkPair(c, d);
  checkPair(a, c);
  return pairedBootstrap(
      a.size(),
      [&](const std::vector<std::size_t>& rows) {
        return spearman(atRows(a, rows), atRows(b, rows)) - spearman(atRows(c, rows), atRows(d, rows));
      },
      resamples, seed);
}

std::vector<double> atRows(const std::vector<double>& x, const std::vector<std::size_t>& rows) {
  std::vector<double> out(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) out[k] = x.at(rows[k]);
  return out;
}

Interval pairedBootstrap(std::size_t n, const RowStatistic& statistic, int resamples, std::uint64_t seed) {
  if (n < 2) throw std::invalid_argument("pairedBootstrap: n >= 2");
  if (resamples < 1) throw std::invalid_argument("pairedBootstrap: resamples >= 1");
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> row(0, n - 1);
  std::vector<std::size_t> rows(n);
  std::vector<double> values;
  values.reserve(resamples);
  for (int s = 0; s < resamples; ++s) {
    for (std::size_t k = 0; k < n; ++k) rows[k] = row(rng);
    const double x = statistic(rows);
    if (std::isfinite(x)) values.push_back(x);
  }
  if (values.empty()) return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  std::sort(values.begin(), values.end());
  // Percentiles by the nearest rank.
  auto at = [&](double q) {
    const double pos = q * static_cast<double>(values.size() - 1);
    return values[static_cast<std::size_t>(std::lround(pos))];
  };
  return {at(0.025), at(0.975)};
}

}  // namespace validation
