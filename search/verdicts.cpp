#include "search/verdicts.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "search/experiment_stats.hpp"
#include "search/stats.hpp"

namespace ubot::search {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string fmt(double x) {
  std::ostringstream o;
  o.precision(x != 0 && std::fabs(x) < 0.001 ? 2 : 4);
  if (x != 0 && std::fabs(x) < 0.001)
    o << std::scientific << x;
  else
    o << x;
  return o.str();
}

Decision make(Verdict v, double p, std::string reason) { return Decision{v, p, std::move(reason)}; }

// Student's pooled t; NaN when a sample has fewer than two values.
double studentP(std::span<const double> a, std::span<const double> b) {
  return stats::compare(a, b).student.p;
}

std::string means(std::span<const double> a, std::span<const double> b) {
  return "mean a " + fmt(stats::mean(a)) + ", mean b " + fmt(stats::mean(b));
}

Decision tooFew(std::span<const double> a, std::span<const double> b) {
  return make(Verdict::inconclusive, kNaN,
              "fewer than 2 complete runs (a " + std::to_string(a.size()) + ", b " + std::to_string(b.size()) + ")");
}

}  // namespace

std::vector<double> censoredGenerations(std::span<const std::optional<std::size_t>> reach, std::size_t budget) {
  std::vector<double> g;
  for (const auto& r : reach) g.push_back(static_cast<double>(r ? *r : budget + 1));
  return g;
}

std::string_view to_string(Verdict v) {
  switch (v) {
    case Verdict::reproduced: return "reproduced";
    case Verdict::not_reproduced: return "not reproduced";
    case Verdict::inconclusive: return "inconclusive";
  }
  return "inconclusive";
}

Decision decideBetter(std::span<const double> a, std::span<const double> b, double alpha, const PaperScale& paper) {
  if (a.size() < 2 || b.size() < 2) return tooFew(a, b);
  const double p = studentP(a, b);
  const bool ahead = stats::mean(a) > stats::mean(b);
  const std::size_t n = std::min(a.size(), b.size());
  const std::string figures = means(a, b) + ", Student p " + fmt(p) + ", n " + std::to_string(n);
  if (ahead && p < alpha) return make(Verdict::reproduced, p, figures + " < " + fmt(alpha));
  if (!ahead) return make(Verdict::not_reproduced, p, figures + ": a not ahead");
  if (n >= paper.runs)
    return make(Verdict::not_reproduced, p, figures + ": not significant at the paper's scale");
  return make(Verdict::inconclusive, p, figures + ": ahead, not significant with fewer runs than the paper's " +
                                            std::to_string(paper.runs));
}

Decision decideNoAdvantage(std::span<const double> a, std::span<const double> b) {
  if (a.size() < 2 || b.size() < 2) return tooFew(a, b);
  const double p = studentP(a, b);
  const std::string figures = means(a, b) + ", Student p " + fmt(p);
  if (stats::mean(a) > stats::mean(b) && p < 0.05)
    return make(Verdict::not_reproduced, p, figures + ": a significantly better");
  return make(Verdict::reproduced, p, figures + ": a not significantly better");
}

Decision decideNoDifference(std::span<const double> a, std::span<const double> b) {
  if (a.size() < 2 || b.size() < 2) return tooFew(a, b);
  const double p = studentP(a, b);
  const std::string figures = means(a, b) + ", Student p " + fmt(p);
  if (p < 0.05) return make(Verdict::not_reproduced, p, figures + " < 0.05: they differ");
  return make(Verdict::reproduced, p, figures + " >= 0.05");
}

Decision decideSooner(std::span<const std::optional<std::size_t>> a, std::span<const std::optional<std::size_t>> b,
                      std::size_t budget, const PaperScale& paper) {
  if (a.empty() || b.empty())
    return make(Verdict::inconclusive, kNaN, "an experiment without complete runs");
  const std::vector<double> ga = censoredGenerations(a, budget), gb = censoredGenerations(b, budget);
  const stats::MannWhitney u = stats::mannWhitneyU(ga, gb);
  // U of a below its null mean: a's generations rank lower (sooner).
  const bool sooner = u.u < 0.5 * static_cast<double>(ga.size() * gb.size());
  const std::size_t n = std::min(a.size(), b.size());
  const std::string figures = "Mann-Whitney U " + fmt(u.u) + " of " + fmt(double(ga.size() * gb.size())) +
                              ", p " + fmt(u.p) + ", n " + std::to_string(n) + ", G " + std::to_string(budget);
  if (sooner && u.p < 0.05) return make(Verdict::reproduced, u.p, figures + ": a sooner");
  if (!sooner) return make(Verdict::not_reproduced, u.p, figures + ": a not sooner");
  if (n >= paper.runs && budget >= paper.generations)
    return make(Verdict::not_reproduced, u.p, figures + ": not significant at the paper's scale");
  return make(Verdict::inconclusive, u.p, figures + ": sooner, not significant below the paper's scale");
}

Decision decideReach(std::span<const std::optional<std::size_t>> a, std::size_t budget, double paper_mean,
                     bool more_than) {
  if (a.empty()) return make(Verdict::inconclusive, kNaN, "no complete runs");
  const stats::ReachSummary s = stats::summariseReach(a, budget);
  const bool all = s.reached == s.runs;
  const double lower = s.mean_counting_budget;  // = the mean when every run reached it
  const std::string figures = std::to_string(s.reached) + " of " + std::to_string(s.runs) + " runs reached it in " +
                              std::to_string(budget) + " generations, mean " + (all ? "" : ">= ") + fmt(lower) +
                              " against the paper's " + (more_than ? "> " : "") + fmt(paper_mean);
  if (more_than) {
    if (lower > paper_mean) return make(Verdict::reproduced, kNaN, figures);
    if (all) return make(Verdict::not_reproduced, kNaN, figures);
    return make(Verdict::inconclusive, kNaN, figures + ": the budget leaves it open");
  }
  if (all) {
    const bool close = lower >= 0.5 * paper_mean && lower <= 2.0 * paper_mean;
    return make(close ? Verdict::reproduced : Verdict::not_reproduced, kNaN,
                figures + (close ? ": within a factor 2" : ": not within a factor 2"));
  }
  if (lower > 2.0 * paper_mean) return make(Verdict::not_reproduced, kNaN, figures + ": above twice the paper's");
  return make(Verdict::inconclusive, kNaN, figures + ": the budget leaves it open");
}

Decision decideMoreRuns(std::size_t with_a, std::size_t runs_a, std::size_t with_b, std::size_t runs_b,
                        const PaperScale& paper) {
  if (runs_a == 0 || runs_b == 0) return make(Verdict::inconclusive, kNaN, "an experiment without complete runs");
  const double p = stats::fisherExactP(static_cast<unsigned>(with_a), static_cast<unsigned>(runs_a - with_a),
                                       static_cast<unsigned>(with_b), static_cast<unsigned>(runs_b - with_b));
  const std::size_t n = std::min(runs_a, runs_b);
  const std::string figures = std::to_string(with_a) + "/" + std::to_string(runs_a) + " against " +
                              std::to_string(with_b) + "/" + std::to_string(runs_b) + ", Fisher p " + fmt(p);
  // Compared as fractions: the experiments may have different run counts.
  const bool more = static_cast<double>(with_a) * runs_b > static_cast<double>(with_b) * runs_a;
  if (more && p < 0.05) return make(Verdict::reproduced, p, figures);
  if (!more) return make(Verdict::not_reproduced, p, figures + ": a not more");
  if (n >= paper.runs) return make(Verdict::not_reproduced, p, figures + ": not significant at the paper's scale");
  return make(Verdict::inconclusive, p, figures + ": more, not significant with fewer runs than the paper's");
}

Decision decideRolling(std::size_t gaits, std::size_t rolling, std::size_t at_edge, std::size_t minimum) {
  const std::string figures = std::to_string(rolling) + " of " + std::to_string(gaits) + " roll, " +
                              std::to_string(at_edge) + " of " + std::to_string(gaits) + " have 1-2 genes at a bound";
  if (gaits < minimum)
    return make(Verdict::inconclusive, kNaN, figures + ": fewer than " + std::to_string(minimum) + " gaits");
  const bool ok = 2 * rolling >= gaits && 2 * at_edge >= gaits;
  return make(ok ? Verdict::reproduced : Verdict::not_reproduced, kNaN, figures);
}

}  // namespace ubot::search
