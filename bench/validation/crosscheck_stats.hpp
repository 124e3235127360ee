#pragma once
// How well two lists of numbers (one per controller) agree.
#include <cstdint>
#include <functional>
#include <vector>

namespace validation {

struct Agreement {
  int n = 0;
  double pearson = 0;
  double spearman = 0;         // Pearson of the ranks; ties get their average rank
  double median_abs_diff = 0;  // median of |a_k - b_k|
  double max_abs_diff = 0;
};

// Throws std::invalid_argument unless a and b have the same size >= 2.
// A list with no spread gives a correlation of NaN.
Agreement agreement(const std::vector<double>& a, const std::vector<double>& b);

double pearson(const std::vector<double>& a, const std::vector<double>& b);
double spearman(const std::vector<double>& a, const std::vector<double>& b);
std::vector<double> ranks(const std::vector<double>& x);  // 1-based, average ranks for ties
double median(std::vector<double> x);

// The central 95 % of rho(a, b) - rho(c, d), rho Spearman's, over `resamples`
// paired bootstrap resamples of the rows (the same rows drawn for all four
// lists, std::mt19937_64(seed)): whether two agreements on the same
// controllers differ by more than the controllers drawn. Throws
// std::invalid_argument unless all four have the same size >= 2.
struct Interval {
  double low = 0, high = 0;
};
Interval spearmanDifference(const std::vector<double>& a, const std::vector<double>& b, const std::vector<double>& c,
                            const std::vector<double>& d, int resamples = 10000, std::uint64_t seed = 1);

// The central 95 % of statistic(rows) over `resamples` paired bootstrap
// resamples of n rows (row indices drawn as spearmanDifference draws them,
// which is this with rho(a, b) - rho(c, d)); non-finite values left out.
// Throws std::invalid_argument unless n >= 2 and resamples >= 1.
using RowStatistic = std::function<double(const std::vector<std::size_t>& rows)>;
Interval pairedBootstrap(std::size_t n, const RowStatistic& statistic, int resamples = 10000, std::uint64_t seed = 1);

// The lists `x` at the given rows, in order.
std::vector<double> atRows(const std::vector<double>& x, const std::vector<std::size_t>& rows);

}  // namespace validation
