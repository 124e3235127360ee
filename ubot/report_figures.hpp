#pragma once
// The figures of an evolution study as plain data for the report page
// (docs/report.md): convergence curves with a 95 % band, generations to the
// threshold, the final best of each run, the statistics of `ubot stats`,
// and each experiment's results in its behaviour space.
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "search/experiment_comparison.hpp"

namespace ubot {

// Half width of the 95 % confidence interval of the mean of `x`
// (t quantile with n − 1 degrees of freedom times sd / √n); NaN for n < 2.
double meanConfidence95(std::span<const double> x);

// Per experiment: name, algorithm, behaviour, generations, the runs' best-so-far
// curves, their mean and band, the generations to the threshold (null:
// never), the final bests; and the table of means and pairwise p-values.
// Numbers are rounded to kFigureDigits decimals (far below a pixel), -inf and
// NaN become null.
nlohmann::json convergenceFigures(const search::ExperimentComparison& c, const std::vector<std::string>& names);

// How the page names experiments: each directory's last component, or the
// directory as given when two share it.
std::vector<std::string> experimentNames(const std::vector<std::string>& dirs);

inline constexpr int kFigureDigits = 4;

// The points of each run's results (up to `per_run`, best first) in the
// experiment's behaviour space: the end position for behaviour 3 and 4, the
// first two principal components of the behaviour vectors for 1 and 2 (with
// the share of the variance they explain). Each point carries its run and
// rank, so the page can colour it by pattern where one is known.
nlohmann::json behaviourFigure(const search::ExperimentSummary& e, std::size_t per_run, const std::string& name);

// x rounded to `digits` decimals; null for NaN and infinities.
nlohmann::json roundedNumber(double x, int digits = kFigureDigits);

}  // namespace ubot
