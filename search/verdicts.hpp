#pragma once
// The rules that decide whether a claim of the paper is reproduced, from the
// figures of replicate runs (docs/reproduction.md, "The rules"). Generic:
// samples, censored first-hitting generations and counts, nothing of robots.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ubot::search {

enum class Verdict { reproduced, not_reproduced, inconclusive };
std::string_view to_string(Verdict v);  // "reproduced", "not reproduced", "inconclusive"

struct Decision {
  Verdict verdict = Verdict::inconclusive;
  double p = 0;        // the p-value that decided it (NaN where none did)
  std::string reason;  // which row of the rule applied, with its numbers
};

// The scale a refutation needs: the paper's replicate runs and budget.
struct PaperScale {
  std::size_t runs = 30;
  std::size_t generations = 500;
};

// a's sample exceeds b's: Student's pooled t-test at alpha.
Decision decideBetter(std::span<const double> a, std::span<const double> b, double alpha, const PaperScale& paper);
// a is not significantly better than b (Student's t at 0.05).
Decision decideNoAdvantage(std::span<const double> a, std::span<const double> b);
// a and b do not differ (Student's t at 0.05).
Decision decideNoDifference(std::span<const double> a, std::span<const double> b);
// a reaches the threshold sooner: Mann–Whitney U on the generations to reach
// it, runs that never did tied at budget + 1.
Decision decideSooner(std::span<const std::optional<std::size_t>> a, std::span<const std::optional<std::size_t>> b,
                      std::size_t budget, const PaperScale& paper);
// Per run the generations to reach the threshold, a run that never did at
// budget + 1 (tied last): what decideSooner ranks.
std::vector<double> censoredGenerations(std::span<const std::optional<std::size_t>> reach, std::size_t budget);
// a's mean generations to the threshold is paper_mean (more_than: exceeds it).
Decision decideReach(std::span<const std::optional<std::size_t>> a, std::size_t budget, double paper_mean,
                     bool more_than);
// More runs of a than of b have the property: Fisher's exact test.
Decision decideMoreRuns(std::size_t with_a, std::size_t runs_a, std::size_t with_b, std::size_t runs_b,
                        const PaperScale& paper);
// Of `gaits` long-distance results, `rolling` roll and `at_edge` have one or
// two bounded genes at a bound; decided from at least `minimum` gaits.
Decision decideRolling(std::size_t gaits, std::size_t rolling, std::size_t at_edge, std::size_t minimum = 10);

}  // namespace ubot::search
